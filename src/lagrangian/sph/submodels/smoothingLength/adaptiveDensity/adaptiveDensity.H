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
    Foam::smoothingLengthModels::adaptiveDensity

Description
    Adaptive kernel density estimation (Abramson 1982, Silverman 1986; the
    seed's eqs. 2.19-2.21 and 4.5): a pilot density rho~ with one length h0,
    then per particle
        lambda_i = (rho~_i / g)^(-epsilon),   h_i = clamp(lambda_i h0, hMin, hMax)
    with g the geometric mean of rho~ (eq. 2.21) or the arithmetic mean (the
    seed's 4.5), optionally trimmed: the lowest and highest `trim` fractions
    of rho~ left out of the mean, so a few stray particles do not move it.
    Sparse particles get longer kernels, dense ones shorter; epsilon = 1/d
    keeps the neighbour count about constant. The density is then summed
    again with the new h by the cloud.

        smoothingLength
        {
            type      adaptiveDensity;
            h0        0.0019;     // pilot length (required: a restart reads
                                  // adapted h, so h0 cannot come from them)
            epsilon   0.5;        // in [0, 1]; default 1/d
            mean      geometric;  // or arithmetic
            trim      0;          // in [0, 0.5)
            hMin      0.00095;    // default h0/4
            hMax      0.0076;     // default 4 h0
            interval  1;          // adapt every N steps
            gate      0;          // > 0: adapt only where needed (below)
        }

    Adapting only where it is needed (the seed's future work): with
    `gate g`, particles whose current density is at least g times the mean
    (the bulk, away from free surfaces and sparse regions) keep h0 and get
    no pilot sum; the pilot is summed for the others only, and the mean of
    eq. 2.21 is taken over the current densities of all. Default 0: off.

SourceFiles
    adaptiveDensity.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModels_adaptiveDensity_H
#define smoothingLengthModels_adaptiveDensity_H

#include "smoothingLengthModel.H"
#include "Enum.H"

namespace Foam
{
namespace smoothingLengthModels
{

class adaptiveDensity
:
    public smoothingLengthModel
{
public:

    enum class meanType { geometric, arithmetic };
    static const Enum<meanType> meanTypeNames;

private:

    scalar h0_;
    scalar epsilon_;
    const meanType mean_;
    const scalar trim_;
    scalar hMin_, hMax_;
    const label interval_;
    const scalar gate_;
    label calls_;

public:

    TypeName("adaptiveDensity");

    explicit adaptiveDensity(const dictionary& dict);

    //- g of eq. 2.21 (geometric) or 4.5 (arithmetic), trimmed
    static scalar meanDensity(const scalarField& rho, const meanType mean, const scalar trim);

    //- lambda_i = (rho_i/g)^(-epsilon)
    static tmp<scalarField> lambda
    (
        const scalarField& rho,
        const scalar epsilon,
        const meanType mean,
        const scalar trim
    );

    scalar h0() const { return h0_; }
    scalar epsilon() const { return epsilon_; }

    virtual void initialise(sphFluidState& s);

    virtual bool correct
    (
        sphFluidState& s,
        const sphKernelTable& W,
        const densityFunction& density
    );
};

} // End namespace smoothingLengthModels
} // End namespace Foam

#endif
