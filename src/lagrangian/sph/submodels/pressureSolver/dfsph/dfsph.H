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
    Foam::pressureSolvers::dfsph

Description
    Divergence-free SPH (Bender & Koschier 2015, 2017): a divergence solve
    on the velocity the last step left, then the density solve, in the
    order of the authors' code (SPlisHSPlasH).
    `pressureSolver { type dfsph; }`; the keywords, the step and the
    iteration are implicitSolver's.

SourceFiles
    dfsph.C

\*---------------------------------------------------------------------------*/

#ifndef pressureSolvers_dfsph_H
#define pressureSolvers_dfsph_H

#include "implicitSolver.H"

namespace Foam
{
namespace pressureSolvers
{

class dfsph
:
    public implicitSolver
{
public:

    TypeName("dfsph");

    dfsph(const dictionary& dict, sphCloud& cloud)
    :
        implicitSolver(typeName, true, dict, cloud)
    {}
};

} // End namespace pressureSolvers
} // End namespace Foam

#endif
