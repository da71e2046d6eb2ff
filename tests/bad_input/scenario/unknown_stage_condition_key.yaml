# bad input: 'coeficient' in a local_damping condition of a stage
# exit: 2
# message: {file}:14:52: stages[0].conditions[0]: boundary condition 'local_damping' has no parameter 'coeficient'
# message: did you mean 'coefficient'?
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
stages:
  - name: settle
    duration: 0.01
    conditions: [{type: local_damping, coeficient: 0.7}]
