"""Text for the command line: the list of built-in cases and the state of a run."""

from __future__ import annotations

from ..cases import builtin_cases, load_case
from ..errors import CaseError
from ..io.run_directory import RunDirectory


def _parameters(values: dict) -> str:
    return " ".join(f"{key}={value!r}" if isinstance(value, str) else f"{key}={value:g}"
                    if isinstance(value, float) else f"{key}={value}"
                    for key, value in values.items())


def case_listing() -> str:
    """Every built-in case: name, one line of description, resolved scene parameters,
    the scheme options its file sets and its run length."""
    lines = []
    for name in builtin_cases():
        try:
            case = load_case(name)
        except CaseError as error:
            lines += [name, f"    invalid case file: {error}", ""]
            continue
        resolved = case.resolved()
        default_scheme = type(case.scene.scheme)().as_dict()
        scheme = {key: value for key, value in resolved["scheme"].items()
                  if value != default_scheme[key]}
        lines += [f"{name}  ({case.scene.name} scene)",
                  f"    {case.description}",
                  f"    scene:  {_parameters(resolved['scene'])}",
                  f"    scheme: {_parameters(scheme) if scheme else 'defaults'}",
                  *([f"    derived: {_parameters(case.scene.highlights())}"]
                    if case.scene.highlights() else []),
                  f"    run:    t_end={case.run.t_end:.4g} s, output every "
                  f"{case.output.interval:.4g} s, dx={case.scene.dx:.4g} m, "
                  f"c0={case.scene.c0:.4g} m/s", ""]
    lines.append("Run one with `pysph-f run NAME`; change any key with "
                 "--set section.key=value.")
    return "\n".join(lines)


def run_report(directory: RunDirectory) -> str:
    """What ``pysph-f info DIR`` prints."""
    summary = directory.summary()
    if summary is None:
        raise CaseError(str(directory.path), "holds no run (no summary.json)")
    metadata = directory.metadata() if directory.snapshots.exists() else {}
    times = directory.times() if directory.snapshots.exists() else []
    status = summary["status"]
    if status == "running":
        status = (f"running, or killed before it could finish (continue it with "
                  f"`pysph-f run --restart {directory.path}`)")
    # the step loop shortens its last step to land on each output time: min and max
    # are over the steps the stability limits chose, the mean over all steps
    dt = ("dt {dt_min:.3g} / {dt_mean:.3g} / {dt_max:.3g} s (min / mean / max; min and "
          "max of the stability-limited steps)".format(**summary)
          if summary["dt_min"] is not None else "no steps")
    lines = [
        f"run {directory.path}: case {summary['case']} (scene {summary['scene']})",
        f"  status     {status}",
        f"  particles  {summary['n_fluid']} fluid, {summary['n_wall']} wall, "
        f"{summary['n_body']} body",
        f"  time       t = {summary['t']:.6g} s of {summary['t_end']:.6g} s, "
        f"{summary['steps']:,} steps, {dt}",
        f"  cost       {summary['wall_s']:.1f} s wall, "
        f"{summary['particle_steps_per_s']:.3g} particle-steps/s, "
        f"{summary['threads']} thread(s), {summary['restarts']} restart(s)",
    ]
    if metadata:
        lines.append(f"  scales     dx = {metadata['dx']:.4g} m, h = {metadata['h']:.4g} m, "
                     f"c0 = {metadata['c0']:.4g} m/s, T_ref = {metadata['time_scale']:.4g} s")
    if len(times):
        lines.append(f"  snapshots  {len(times)}, t = {times[0]:.4g} .. {times[-1]:.4g} s "
                     f"({directory.snapshots.name}, {directory.xdmf.name})")
    if "failure" in summary:
        lines.append(f"  failure    {summary['failure']['message']}")
    for name, probe in summary["probes"].items():
        unit = f" {probe['unit']}" if probe["unit"] else ""
        if probe["min"] is None:
            lines.append(f"  probe      {name}: no value")
        else:
            lines.append(f"  probe      {name}: min {probe['min']:.5g}{unit} "
                         f"(t = {probe['t_min']:.4g} s), max {probe['max']:.5g}{unit} "
                         f"(t = {probe['t_max']:.4g} s)")
    lines.append(f"  built by   pysph_f {summary['pysph_f_version']}, "
                 f"git {summary['git_revision'] or 'unknown'}")
    return "\n".join(lines)
