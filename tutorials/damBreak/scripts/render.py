# pvbatch script: ParaView opens what foamToVTK wrote for the SPH cloud and
# the interFoam twin, checks the cloud's arrays, and renders both at the
# same time (t = 0.15 s) into one PNG: SPH particles (red) and the
# boundary particles behind the walls (grey) over the interFoam water
# fraction (blue).
# Usage: pvbatch render.py SPH_CASE INTERFOAM_CASE PNG
import glob
import os
import re
import sys
from paraview.simple import *  # noqa: F401,F403

sphCase, ifCase, png = sys.argv[1:4]


def at_time(files, t):
    """The file whose foamToVTK header comment names the time nearest t."""
    def time_of(f):
        with open(f, errors='ignore') as fh:
            return float(re.search(r"time='([^']*)'", fh.read(400)).group(1))
    return min(files, key=lambda f: abs(time_of(f) - t))


cloudFile = at_time(glob.glob(os.path.join(sphCase, 'VTK', 'lagrangian', 'sph', 'sph_*.vtp')), 0.15)
meshFiles = glob.glob(os.path.join(ifCase, 'VTK', '*_*', 'internal.vtu'))
cloud = XMLPolyDataReader(FileName=[cloudFile])
cloud.UpdatePipeline()
info = cloud.GetDataInformation()
arrays = [cloud.PointData.GetArray(i).Name for i in range(len(cloud.PointData))]
print(f'ParaView read {os.path.basename(cloudFile)}: '
      f'{info.GetNumberOfPoints()} particles, arrays {sorted(arrays)}')
missing = {'U', 'rho', 'p', 'h', 'mass'} - set(arrays)
if info.GetNumberOfPoints() == 0 or missing:
    print(f'ParaView check failed: missing {missing}')
    sys.exit(1)

view = CreateView('RenderView')
SetActiveView(view)
view.ViewSize = [1200, 900]
view.OrientationAxesVisibility = 0
if meshFiles:
    water = XMLUnstructuredGridReader(FileName=[at_time(meshFiles, 0.15)])
    d = Show(water, view)
    ColorBy(d, ('CELLS', 'alpha.water'))
    d.LookupTable = GetColorTransferFunction('alpha.water')
    d.LookupTable.ApplyPreset('Blues', True)
    # The preset runs dark to light: water (alpha 1) dark blue, air light
    d.LookupTable.InvertTransferFunction()
    d.LookupTable.RescaleTransferFunction(0, 1)


def show_points(source, radius, colour):
    """Particles in one colour, lifted in front of the slab's front face
    (they lie on its mid-plane); foamToVTK's clouds have points but no
    vertex cells: Point Gaussian draws them."""
    lifted = Transform(Input=source)
    lifted.Transform.Translate = [0, 0, 0.01]
    d = Show(lifted, view)
    d.SetRepresentationType('Point Gaussian')
    d.GaussianRadius = radius
    d.ColorArrayName = ['POINTS', '']
    d.AmbientColor = d.DiffuseColor = colour


# The boundary particles the SPH fluid feels (sphFoam's
# postProcessing/sphWalls), grey, where the run wrote them
wallFiles = glob.glob(os.path.join(sphCase, 'postProcessing', 'sphWalls', 'sphWalls_*.vtk'))
if wallFiles:
    walls = LegacyVTKReader(FileNames=[max(wallFiles, key=os.path.getmtime)])
    walls.UpdatePipeline()
    print(f'ParaView read {len(wallFiles)} wall files: '
          f'{walls.GetDataInformation().GetNumberOfPoints()} boundary particles')
    show_points(walls, 0.002, [0.45, 0.45, 0.45])
show_points(cloud, 0.0025, [0.9, 0.2, 0.1])
view.CameraPosition = [0.29, 0.22, 2]
view.CameraFocalPoint = [0.29, 0.22, 0]
view.CameraViewUp = [0, 1, 0]
view.ResetCamera()
Render(view)
SaveScreenshot(png, view)
print(f'rendered {png}')
