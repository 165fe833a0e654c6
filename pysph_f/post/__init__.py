"""Post-processing of run files: free surface, vorticity, grid interpolation, figures.

Everything here reads the files a run wrote (pysph_f.io) and the numbers it recorded;
it never touches a solver nor builds a scene.
"""

from .animation import animate
from .figures import make_figures
from .free_surface import FreeSurface, detect_free_surface
from .interpolation import Grid, interpolate
from .run_view import RunView
from .sph import KernelSpec
from .vorticity import vorticity

__all__ = ["FreeSurface", "Grid", "KernelSpec", "RunView", "animate", "detect_free_surface",
           "interpolate", "make_figures", "vorticity"]
