/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "implicitSolver.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

template<class Rate, class Apply, class Error>
Foam::label Foam::implicitSolver::projectedJacobi
(
    const scalarField& alpha,
    const scalar invDt2,
    const scalar rho0,
    const scalar tolerance,
    const label minIterations,
    const label maxIterations,
    const scalar relaxation,
    const bool monotone,
    const Rate& rate,
    const Apply& apply,
    const Error& error,
    scalarField& p,
    scalarField& dp,
    scalarField& drhodt,
    scalar& finalError
)
{
    const label n = p.size();
    dp.setSize(n);

    // Projected Jacobi on p >= 0, e <= 0, p e = 0: where the fluid is
    // under pressure its error is signed, so a pressure that pushed too
    // hard relaxes; where it is not, only compression counts. Monotone:
    // only compression counts anywhere, so p only grows within a solve
    // (SPlisHSPlasH's DFSPH), which stays bounded at relaxation 1 where
    // the signed form needs 0.5
    label it = 0;
    for (;; ++it)
    {
        rate(drhodt);
        scalar sumE = 0;
        #pragma omp parallel for schedule(static) reduction(+:sumE)
        for (label i = 0; i < n; ++i)
        {
            const scalar e = error(i, drhodt[i]);
            const scalar e0 = max(e, scalar(0));
            const scalar signedE = monotone ? e0 : e;
            const scalar pNew =
                max(p[i] + relaxation*signedE*alpha[i]*invDt2, scalar(0));
            dp[i] = pNew - p[i];
            sumE += p[i] > 0 && !monotone ? mag(e) : e0;
        }
        // Over every processor: all stop at the same iteration
        finalError =
            returnReduce(sumE, sumOp<scalar>())
           /max(returnReduce(n, sumOp<label>()), label(1))/rho0;
        if (!std::isfinite(finalError) || finalError > divergedError)
        {
            return it;
        }
        if ((finalError <= tolerance && it >= minIterations) || it >= maxIterations)
        {
            return it;
        }
        p += dp;
        apply(dp);
    }
}


// ************************************************************************* //
