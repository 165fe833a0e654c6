"""Studies made of many runs: parameter sweeps, the stability suite, run time against error."""
