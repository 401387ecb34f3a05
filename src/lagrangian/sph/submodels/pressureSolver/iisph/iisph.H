/*---------------------------------------------------------------------------*\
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
