"""PySPH side of benchmarks/peer_pysph.py. RUN BY THE PYSPH VENV, never by pysph_f's.

PySPH's own 2D dam-break example (pysph.examples.dam_break_2d: Koshizuka & Oka column
1 x 2 in a 4 x 4 tank, WCSPH, WendlandQuintic, PEC integrator), with three changes so
that a resolution study compares like with like:

- h and m follow --dx (the example takes them from module constants, dx = 0.03);
- the column holds round(L/dx) x round(2L/dx) particles at spacing dx, so its volume is
  exactly 1 x 2 (the example's get_2d_block puts int(L/dx)+1 points across);
- the front (furthest fluid particle within 2 dx of the bed) is sampled in memory
  during the run, and only the solve is timed (code generation and the C compile
  happen in setup).

    /tmp/pysph_venv/bin/python benchmarks/pysph_dam_break_driver.py --openmp \
        --dx 0.03 --tf 0.63 --disable-output -q --result result.json

Writes result.json: particle counts, steps, solve seconds and the front series
(t [s], x [m] measured from the upstream wall face).
"""

import json
import time

import numpy as np
from pysph.base.utils import get_particle_array
from pysph.examples import dam_break_2d as example
from pysph.tools.geometry import get_2d_tank

FRONT_BAND = 2.0          # in dx above the bed, as pysph_f's front probe
SAMPLE_INTERVAL = 0.005   # s between front samples


class ConsistentDamBreak(example.DamBreak2D):

    def add_user_options(self, group):
        super().add_user_options(group)
        group.add_argument("--result", action="store", dest="result", default="result.json",
                           help="JSON file for counts, timing and the front series.")
        # pysph_f's column at H/dx = resolution: passed so both codes hold the same particles
        group.add_argument("--columns", action="store", type=int, dest="columns", default=0,
                           help="Particles across the column (default round(L/dx)).")
        group.add_argument("--rows", action="store", type=int, dest="rows", default=0,
                           help="Particles up the column (default round(2L/dx)).")

    def consume_user_options(self):
        super().consume_user_options()
        self.front_t, self.front_x = [], []
        self.next_sample = 0.0

    def create_particles(self):
        dx, L, H = self.dx, example.fluid_column_width, example.fluid_column_height
        h, m = self.hdx * dx, dx * dx * example.ro
        # the example's tank: inner wall layers on x = 0, x = 4 and y = 0, 4 layers
        xt, yt = get_2d_tank(dx=dx, length=example.container_width,
                             height=example.container_height, base_center=[2, 0],
                             num_layers=4)
        # the wall faces lie half a spacing inside the inner layers: fluid fills
        # [dx/2, dx/2 + nx dx] x [dx/2, dx/2 + ny dx] with particles at cell centres
        nx = self.options.columns or int(round(L / dx))
        ny = self.options.rows or int(round(H / dx))
        xf, yf = np.meshgrid(dx * (1 + np.arange(nx)), dx * (1 + np.arange(ny)))
        fluid = get_particle_array(name="fluid", x=xf.ravel(), y=yf.ravel(), h=h, m=m,
                                   rho=example.ro)
        boundary = get_particle_array(name="boundary", x=xt, y=yt, h=h, m=m,
                                      rho=example.ro)
        self.scheme.setup_properties([fluid, boundary])
        self.n_fluid, self.n_boundary = fluid.get_number_of_particles(), len(xt)
        return [fluid, boundary]

    def post_step(self, solver):
        if solver.t + 1e-12 < self.next_sample:
            return
        self.next_sample += SAMPLE_INTERVAL
        fluid = self.particles[0]
        wall_face = 0.5 * self.dx
        near_bed = fluid.y - wall_face < FRONT_BAND * self.dx
        self.front_t.append(float(solver.t))
        self.front_x.append(float(fluid.x[near_bed].max() - wall_face)
                            if near_bed.any() else float("nan"))

    def solve(self):
        started = time.perf_counter()
        super().solve()
        self.solve_seconds = time.perf_counter() - started


def main():
    app = ConsistentDamBreak()
    app.setup()
    app.post_step(app.solver)  # the initial front
    app.solve()
    with open(app.options.result, "w") as f:
        json.dump(dict(n_fluid=app.n_fluid, n_boundary=app.n_boundary,
                       steps=int(app.solver.count), t_final=float(app.solver.t),
                       solve_seconds=app.solve_seconds, c0=float(app.co),
                       h=app.hdx * app.dx, front_t=app.front_t, front_x=app.front_x), f)


if __name__ == "__main__":
    main()
