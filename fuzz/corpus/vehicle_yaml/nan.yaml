chassis:
  mass_kg: .nan
