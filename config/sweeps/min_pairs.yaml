description: The fewest pairs of a gesture's correlation that the plan trusts (fewer leave the unit n/a at that rate).
parameters:
  plan.min_pairs: [10, 20, 40]
