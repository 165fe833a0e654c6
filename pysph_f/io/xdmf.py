"""XDMF description of a snapshot file, so that ParaView opens the series directly.

Written in the one form that ParaView's default XDMF3 reader was seen to open for
particles (TOOLCHAIN.md): Polyvertex topology, ``GeometryType="XY"`` from the (n, 2)
``vectors/position`` dataset, scalars from (n,) datasets, vectors from (n, 2) datasets, and
the steps as a temporal collection. It is generated from the HDF5 file itself, so it
names only datasets that exist.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from .atomic import write_text_atomically
from .h5part import VECTOR_GROUP, step_structure

POSITION = f"{VECTOR_GROUP}/position"


def _data_item(file_name: str, group: str, dataset: str, shape: tuple, dtype: np.dtype) -> str:
    number_type = "Float" if dtype.kind == "f" else "Int"
    dimensions = " ".join(str(size) for size in shape)
    return (f'<DataItem Dimensions="{dimensions}" NumberType="{number_type}" '
            f'Precision="{dtype.itemsize}" Format="HDF">{file_name}:/{group}/{dataset}'
            f'</DataItem>')


def xdmf_text(h5_path: Path, structure: list[dict] | None = None) -> str:
    """The XDMF document for every complete step of ``h5_path`` (referenced by its file
    name, so the two files move together); ``structure`` as from step_structure."""
    h5_path = Path(h5_path)
    lines = ['<?xml version="1.0" ?>',
             '<Xdmf xmlns:xi="http://www.w3.org/2001/XInclude" Version="3.0">',
             '  <Domain>',
             '    <Grid Name="particles" GridType="Collection" CollectionType="Temporal">']
    for step in structure if structure is not None else step_structure(h5_path):
        group, n, datasets = step["name"], step["n"], step["datasets"]
        lines += [f'      <Grid Name={quoteattr(group)} GridType="Uniform">',
                  f'        <Time Value="{step["time"]!r}"/>',
                  f'        <Topology TopologyType="Polyvertex" NumberOfElements="{n}" '
                  f'NodesPerElement="1"/>',
                  '        <Geometry GeometryType="XY">',
                  '          ' + _data_item(h5_path.name, group, POSITION,
                                            *datasets[POSITION]),
                  '        </Geometry>']
        for name, (shape, dtype) in datasets.items():
            if name in (POSITION, "x", "y", "z") or shape[0] != n:
                continue
            kind = "Vector" if len(shape) == 2 else "Scalar"
            lines += [f'        <Attribute Name={quoteattr(name.split("/")[-1])} '
                      f'AttributeType="{kind}" '
                      f'Center="Node">',
                      '          ' + _data_item(h5_path.name, group, name, shape, dtype),
                      '        </Attribute>']
        lines.append('      </Grid>')
    lines += ['    </Grid>', '  </Domain>', '</Xdmf>', '']
    return "\n".join(lines)


def write_xdmf(h5_path: Path, xdmf_path: Path) -> None:
    """(Re)write the XDMF file beside the snapshots, replacing it atomically."""
    write_text_atomically(xdmf_path, xdmf_text(h5_path))


class XdmfIndex:
    """Keeps the XDMF file of a growing snapshot file up to date, reading only the
    steps added since the last update (steps never change once complete)."""

    def __init__(self, h5_path: Path, xdmf_path: Path):
        self.h5_path = Path(h5_path)
        self.xdmf_path = Path(xdmf_path)
        self._known: dict[str, dict] = {}

    def update(self) -> None:
        structure = step_structure(self.h5_path, self._known)
        self._known = {step["name"]: step for step in structure}
        write_text_atomically(self.xdmf_path, xdmf_text(self.h5_path, structure))
