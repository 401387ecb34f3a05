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
    Foam::pressureSolvers::iisph

Description
    Implicit incompressible SPH (Ihmsen et al. 2014): the density solve
    alone, relaxed Jacobi on the pressure Poisson equation with the
    exact diagonal, half the last pressure as the start (the paper's
    omega 0.5 and warm start).
    `pressureSolver { type iisph; }`; the keywords, the step and the
    iteration are implicitSolver's.

SourceFiles
    iisph.C

\*---------------------------------------------------------------------------*/

#ifndef pressureSolvers_iisph_H
#define pressureSolvers_iisph_H

#include "implicitSolver.H"

namespace Foam
{
namespace pressureSolvers
{

class iisph
:
    public implicitSolver
{
public:

    TypeName("iisph");

    iisph(const dictionary& dict, sphCloud& cloud)
    :
        implicitSolver(typeName, false, dict, cloud)
    {}
};

} // End namespace pressureSolvers
} // End namespace Foam

#endif
