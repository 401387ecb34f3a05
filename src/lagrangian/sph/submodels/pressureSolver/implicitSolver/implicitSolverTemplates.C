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
    // hard relaxes; where it is not, only compression counts. Relaxed by
    // half (as IISPH): the factor is the diagonal alone, and at 0.7 the
    // a/40 dam break already hit the iteration cap in 21 of 400 steps
    label it = 0;
    for (;; ++it)
    {
        rate(drhodt);
        scalar sumE = 0;
        #pragma omp parallel for schedule(static) reduction(+:sumE)
        for (label i = 0; i < n; ++i)
        {
            const scalar e = error(i, drhodt[i]);
            const scalar pNew = max(p[i] + 0.5*e*alpha[i]*invDt2, scalar(0));
            dp[i] = pNew - p[i];
            sumE += p[i] > 0 ? mag(e) : max(e, scalar(0));
        }
        finalError = sumE/max(n, 1)/rho0;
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
