# bad input: the file is a list of mappings, not a mapping
# exit: 2
# message: {file}: the scenario must be a YAML mapping that starts with 'tsuchi: 1'
- tsuchi: 1
- grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
- time: {duration: 0.01}
