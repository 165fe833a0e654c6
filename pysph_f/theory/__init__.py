"""Exact and theoretical solutions that the validation compares with: arrays in, arrays out."""
