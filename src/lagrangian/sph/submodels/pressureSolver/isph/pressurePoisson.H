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
    Foam::pressurePoisson

Description
    The pressure Poisson equation of a projection step as an Eigen sparse
    matrix over the fluid's neighbour lists, and its Krylov solve. Row i:
        sum_j B_ij (p_i - p_j) + sum_b B_ib (p_i - p_b) = source_i,
        B_ij = -8 m_j/(rho_i + rho_j)^2 (r_ij . grad W_ij)/(r_ij^2 + 0.01 h^2)
    (Shao & Lo 2003; Morris et al. 1997: -div(grad p/rho)), the wall
    pressure p_b the boundary model's linear extrapolation (adami2012,
    under g) folded into the fluid rows. Dirichlet particles (the free
    surface) keep the p they are given and have no row. Solved by Eigen's
    BiCGSTAB (preconditioner diagonal or ILU: IncompleteLUT) or, for a
    symmetric matrix (no walls), ConjugateGradient (diagonal or
    incompleteCholesky), to a relative residual |r|/|b| of tolerance.
    Serial: the matrix spans one processor's particles.

SourceFiles
    pressurePoisson.C

\*---------------------------------------------------------------------------*/

#ifndef pressurePoisson_H
#define pressurePoisson_H

#include "sphFluidState.H"
#include "sphKernelTable.H"
#include "boolList.H"
#include "Enum.H"
#include <memory>

namespace Foam
{

class boundaryModel;

class pressurePoisson
{
public:

    enum class solverType { BiCGSTAB, CG };
    enum class preconditionerType { diagonal, ILU, incompleteCholesky };
    static const Enum<solverType> solverNames;
    static const Enum<preconditionerType> preconditionerNames;

private:

    //- Eigen's matrix and right-hand side (pressurePoisson.C)
    struct system;
    std::unique_ptr<system> sys_;

    const solverType solver_;
    const preconditionerType preconditioner_;
    const scalar tolerance_;
    const label maxIterations_;

    //- Particle -> row (-1: Dirichlet) and row -> particle
    labelList row_;
    labelList particle_;

public:

    pressurePoisson
    (
        const solverType solver,
        const preconditionerType preconditioner,
        const scalar tolerance,
        const label maxIterations
    );

    ~pressurePoisson();

    //- div r_i = sum_j V_j (r_j - r_i) . grad W_ij (walls' V_b = m_b/rho0
    //  included when walls): d inside the fluid, about half of it at a
    //  free surface (Lind et al. 2012's detection)
    static void positionDivergence
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const bool walls,
        const scalar rho0,
        scalarField& divr
    );

    //- The matrix and right-hand side at s's lists; p gives the Dirichlet
    //  particles' values (walls: null for none)
    void assemble
    (
        const sphFluidState& s,
        const sphKernelTable& W,
        const boundaryModel* walls,
        const vector& g,
        const boolList& dirichlet,
        const scalarField& source,
        const scalarField& p
    );

    //- Solve from p (the guess; Dirichlet entries kept): returns the
    //  iterations, residual the relative residual reached
    label solve(scalarField& p, scalar& residual) const;

    //- The matrix's rows and nonzeros
    label nRows() const { return particle_.size(); }
    label nNonZeros() const;

    label maxIterations() const { return maxIterations_; }
    solverType solver() const { return solver_; }
    preconditionerType preconditioner() const { return preconditioner_; }
};

} // End namespace Foam

#endif
