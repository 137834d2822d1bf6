horizon:
  stages_1: forty
