"""Measures of a run that take arrays (probe series, particle fields): errors, events, budgets."""
