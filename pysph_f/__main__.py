"""`python -m pysph_f` runs the command line."""

import sys

from .cli import main

# guarded: the worker processes of a sweep's LocalCluster (multiprocessing's spawn)
# import the main module again, as __mp_main__, and must not run the command line
if __name__ == "__main__":
    sys.exit(main())
