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
    The seed's combined kernel-length adaptation ("Kernel Length
    Adaptation", eqs. 4.2, 4.4, 4.5): from the contours of a target's
    skeleton, the current densities and the previous h,
        h_i = clamp(h_i,prev w_c,i w_d,i, hMin, hMax)
    every `interval` steps, where
      - w_d = (rho_i / rho_g)^(-epsilon), rho_g the mean of the current
        densities (arithmetic, eq. 4.5, or geometric: `mean`); the first
        call sums a density at the starting h for it;
      - w_c (our form of eq. 4.2, skeleton::contourWeight): at each
        skeleton node c taken (`nodes critical`: end, split and merge; or
        `all`), its control particle is the fluid particle nearest to the
        node, with kernel radius R_c = kappa h_prev. With rho_k the
        distances from the node to its level contour along directions in
        the level plane (in 2D, the two in the run's plane), w_c = 1 +
        mean(rho_k - R_c)/R_c, so the control particle's new kernel
        radius is mean(rho_k): the kernel fits the contour. Particles
        within R_c of the node take b w_c + (1 - b), b = W(r, h_c)/W(0, h_c)
        (the nearest node's b where several reach), so h changes smoothly
        away from the node; elsewhere w_c = 1.

        smoothingLength
        {
            type      contourDensity;
            skeleton  { type reebGraph; surface target.stl; levels 16; }
            nodes     critical;   // or all
            epsilon   0.5;        // in [0, 1]; default 1/d
            mean      arithmetic; // the seed's 4.5 (or geometric)
            hMin      0.001;      // required: the clamps of the algorithm
            hMax      0.008;
            interval  1;          // adapt every N steps
            h0        0.002;      // optional: weights on h0 and a pilot
                                  // density at h0 (not h_prev, rho_prev)
        }

    Without `skeleton`, the kernels are fitted at the control model's
    particles instead (the seed's pairing of control and kernel length):
    w_c = h_c/h of the fluid particle nearest to each, h_c the control
    particle's length (keyFrame: its node's contour), blended as above.

    The skeleton's surface is read from constant/triSurface (`surfaceDir`
    to change it). As the seed has it, the weights multiply the previous h,
    so w_d compounds from step to step until the clamps or a balance stop
    it, and its densities, summed at the previous h, feed back: a shorter h
    raises a particle's own term m W(0, h) ~ h^-d and shortens h again.
    Given `h0` (ours): h = h0 w_c w_d with w_d from a pilot density at h0
    (one more density sum, as adaptiveDensity), and R_c = kappa h0.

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
