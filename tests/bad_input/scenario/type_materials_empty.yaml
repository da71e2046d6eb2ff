# bad input: an empty materials list (and a body naming a material)
# exit: 2
# message: {file}:6:12: scenario.materials: expected a list of materials, each with name, law and density
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials: []
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
