# bad input: a file holding only comments (an empty document)
# exit: 2
# message: {file}: the scenario must be a YAML mapping that starts with 'tsuchi: 1'
