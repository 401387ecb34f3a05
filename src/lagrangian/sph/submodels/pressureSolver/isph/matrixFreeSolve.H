/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Function
    Foam::matrixFreeSolve

Description
    A x = b by Eigen's BiCGSTAB where only the product y = A x is given
    (Eigen's matrix-free wrapper: the SPH operators themselves, never
    assembled), Jacobi-preconditioned by invDiag (1/A_ii); from x (the
    guess) to the relative residual tolerance or maxIterations, once more
    from zero after a breakdown of its recurrence. Returns the iterations;
    residual the relative residual reached (NaN on a second breakdown). OpenFOAM's floating-point traps are held over
    the solve (Eigen's breakdown checks may divide by zero).

SourceFiles
    matrixFreeSolve.C

\*---------------------------------------------------------------------------*/

#ifndef matrixFreeSolve_H
#define matrixFreeSolve_H

#include "scalarField.H"
#include <functional>

namespace Foam
{

label matrixFreeSolve
(
    const std::function<void(const scalarField& x, scalarField& y)>& apply,
    const scalarField& invDiag,
    const scalarField& b,
    scalarField& x,
    const scalar tolerance,
    const label maxIterations,
    scalar& residual
);

} // End namespace Foam

#endif
