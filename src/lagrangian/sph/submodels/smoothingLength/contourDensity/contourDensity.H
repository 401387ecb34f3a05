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
    Foam::smoothingLengthModels::contourDensity

Description
    The seed's combined kernel-length adaptation (eqs. 4.2, 4.4, 4.5),
        h_i = clamp(h_i,prev w_c,i w_d,i, hMin, hMax)   every `interval` steps,
    w_d = (rho_i/rho_g)^(-epsilon), rho_g the mean current density
    (arithmetic, eq. 4.5, or geometric); w_c our form of eq. 4.2
    (skeleton::contourWeight): at each node taken, the nearest fluid
    particle's kernel radius becomes mean(rho_k), the node's distances to
    its level contour (w_c = 1 + mean(rho_k - R_c)/R_c, R_c = kappa h_prev);
    particles within R_c take b w_c + (1 - b), b = W(r, h_c)/W(0, h_c).
    Without `skeleton`, w_c = h_c/h at the control model's particles. The
    seed's product on h_prev feeds back (a shorter h raises m W(0, h) and
    shortens h again); given `h0` (ours) the weights multiply h0 and w_d
    comes from a pilot density at h0. Measured: src/lagrangian/sph/README.md,
    "Kernel length", and tutorials/kernelLength.

        smoothingLength
        {
            type        contourDensity;
            skeleton    { type reebGraph; surface target.stl; levels 16; }
            nodes       critical;       // or all
            epsilon     0.5;            // in [0, 1]; default 1/d
            mean        arithmetic;     // or geometric
            hMin        0.001;          // required, as hMax
            hMax        0.008;
            interval    1;
            h0          0.002;          // optional: weights on h0, not h_prev
            surfaceDir  "<constant>/triSurface";    // the skeleton's surface
        }

SourceFiles
    contourDensity.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModels_contourDensity_H
#define smoothingLengthModels_contourDensity_H

#include "smoothingLengthModel.H"
#include "adaptiveDensity.H"
#include "skeleton.H"

namespace Foam
{
namespace smoothingLengthModels
{

class contourDensity
:
    public smoothingLengthModel
{
    //- The target's skeleton and the nodes whose contours weigh (none:
    //  the control particles, controlX_ with fitted lengths controlH_)
    std::unique_ptr<const skeleton> skeleton_;
    labelList nodes_;
    pointField controlX_;
    scalarField controlH_;

    //- Reference length the weights multiply (0: the previous h)
    const scalar h0_;
    scalar epsilon_;
    const adaptiveDensity::meanType mean_;
    const scalar hMin_, hMax_;
    const label interval_;
    label calls_;

protected:

    //- With densityWeight false: w_d = 1 (the contour model)
    contourDensity(const dictionary& dict, const bool densityWeight);

public:

    TypeName("contourDensity");

    explicit contourDensity(const dictionary& dict);

    const skeleton& target() const { return *skeleton_; }
    const labelList& nodes() const { return nodes_; }

    //- w_c at every particle for the current x and h (see Description)
    static tmp<scalarField> contourWeights
    (
        const skeleton& target,
        const labelList& nodes,
        const sphFluidState& s,
        const sphKernelTable& W
    );

    //- Weights w_c at centres with kernel lengths hc, blended into the
    //  particles within reach: b w_c + 1 - b, b = W(r, hc)/W(0, hc)
    static tmp<scalarField> blendedWeights
    (
        const pointField& centres,
        const scalarField& hc,
        const scalarField& wc,
        const sphFluidState& s,
        const sphKernelTable& W
    );

    //- The contour sums are not reduced across processors yet
    virtual bool serialOnly() const { return true; }

    //- The control particles and their fitted lengths (without a skeleton)
    virtual void setControl(const pointField& x, const scalarField& h);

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
