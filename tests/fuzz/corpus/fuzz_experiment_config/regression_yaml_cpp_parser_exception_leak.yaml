# .
experiment:
  name: rock_`ile
  launch: launch
  jam: {window: 5.0, distyaml, cycles: 5.0, drift: 120.0}
