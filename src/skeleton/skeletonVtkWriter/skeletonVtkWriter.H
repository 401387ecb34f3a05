/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::skeletonVtkWriter

Description
    Writes a skeleton as two legacy-VTK polydata files ParaView opens next
    to foamToVTK's output:
        <base>_graph.vtk     nodes (vertices) and edges (lines); point data
                             type (0 end, 1 regular, 2 split, 3 merge),
                             level, size, tangent
        <base>_contours.vtk  each node's closed contours (lines); cell data
                             node, level
    Each file is written under a temporary name and renamed, so a failed
    run never leaves half a file.

SourceFiles
    skeletonVtkWriter.C

\*---------------------------------------------------------------------------*/

#ifndef skeletonVtkWriter_H
#define skeletonVtkWriter_H

#include "skeleton.H"
#include "fileName.H"

namespace Foam
{

class skeletonVtkWriter
{
public:

    //- Write both files; returns their names
    static List<fileName> write(const skeleton& s, const fileName& base);
};

} // End namespace Foam

#endif
