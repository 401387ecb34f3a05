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
    Adaptive kernel density estimation (Abramson 1982, Silverman 1986;
    seed eqs. 2.19-2.21, 4.5): a pilot density rho~ with one length h0,
    then per particle
        lambda_i = (rho~_i/g)^(-epsilon),   h_i = clamp(lambda_i h0, hMin, hMax),
    g the geometric (eq. 2.21) or arithmetic (4.5) mean of rho~, the lowest
    and highest `trim` fractions left out. epsilon = 1/d keeps the
    neighbour count about constant; the cloud sums the density again with
    the new h. With `gate g` (the seed's future work) particles at or above
    g times the mean current density keep h0 and get no pilot sum.

        smoothingLength
        {
            type      adaptiveDensity;
            h0        0.0019;     // required (a restart reads adapted h)
            epsilon   0.5;        // in [0, 1]; default 1/d
            mean      geometric;  // or arithmetic
            trim      0;          // in [0, 0.5)
            hMin      0.00095;    // default h0/4
            hMax      0.0076;     // default 4 h0
            interval  1;          // adapt every N steps
            gate      0;          // > 0: adapt only below g times the mean
        }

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
