# bad input: the file is a single string
# exit: 2
# message: {file}: the scenario must be a YAML mapping that starts with 'tsuchi: 1'
just some text, not a scenario
