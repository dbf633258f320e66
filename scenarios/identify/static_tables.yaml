# Static identification only: polynomial rotor characteristics from the measured tables,
# compared with the paper's Eqs. 4, 5, 9, 10. `tras identify scenarios/identify/static_tables.yaml`
format: tras-identify/1
name: static-tables
description: degree-5 monotone fits of the book unit's measured rotor tables
model: ../models/inteco.yaml
static:
  tail: ../data/tras_static_tail_rotor.csv
  main: ../data/tras_static_main_rotor.csv
  paper_model: ../models/paper.yaml
  degree: 5
  monotone: true
  loss: none
  use_in_model: true                # model.yaml: inteco with the fitted polynomials
