"""Particle generation and body shapes: lattices, still water and walls, hulls, deforming
sections."""
