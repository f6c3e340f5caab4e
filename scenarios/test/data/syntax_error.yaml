# Invalid: a YAML syntax error (the list after position_m is closed with "}" instead of "]").
liftsim_scenario: 1
name: syntax_error
cranes:
  - id: yard
    base: {position_m: [0, 0, 0}
    boom_length_m: 20
