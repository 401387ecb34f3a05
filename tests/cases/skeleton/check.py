# pvbatch: ParaView opens each <name>_graph.vtk / _contours.vtk and finds the
# node and edge counts skeletonExtract reported and the point arrays.
# Usage: pvbatch check.py DIR name nodes edges [name nodes edges ...]
import os
import sys
from paraview.simple import LegacyVTKReader

d, rest = sys.argv[1], sys.argv[2:]
ok = True
for name, nodes, edges in zip(rest[0::3], rest[1::3], rest[2::3]):
    f = os.path.join(d, name + '_graph.vtk')
    if not os.path.exists(f):
        continue  # key-frame entries report per frame; checked by name in run
    r = LegacyVTKReader(FileNames=[f])
    r.UpdatePipeline()
    info = r.GetDataInformation()
    arrays = {r.PointData.GetArray(i).Name for i in range(len(r.PointData))}
    # cells = one vertex per node + one line per edge
    good = (info.GetNumberOfPoints() == int(nodes)
            and info.GetNumberOfCells() == int(nodes) + int(edges)
            and {'type', 'level', 'size', 'tangent'} <= arrays)
    c = LegacyVTKReader(FileNames=[os.path.join(d, name + '_contours.vtk')])
    c.UpdatePipeline()
    print(f'ParaView {name}: {info.GetNumberOfPoints()} points, '
          f'{info.GetNumberOfCells()} cells, arrays {sorted(arrays)}; '
          f'contours {c.GetDataInformation().GetNumberOfCells()} loops'
          + ('' if good else '  <-- MISMATCH'))
    ok = ok and good
sys.exit(0 if ok else 1)
