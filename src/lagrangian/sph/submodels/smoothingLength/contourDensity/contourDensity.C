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

#include "contourDensity.H"
#include "keywords.H"
#include "readEnum.H"
#include "skeletonModel.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace smoothingLengthModels
{
    defineTypeNameAndDebug(contourDensity, 0);
    addToRunTimeSelectionTable(smoothingLengthModel, contourDensity, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::smoothingLengthModels::contourDensity::contourDensity
(
    const dictionary& dict,
    const bool densityWeight
)
:
    smoothingLengthModel(dict),
    h0_(keywords::getOrDefault<scalar>(dict, "h0", 0)),
    epsilon_(densityWeight ? keywords::getOrDefault<scalar>(dict, "epsilon", -1) : 0),
    mean_
    (
        readEnum(adaptiveDensity::meanTypeNames, "mean", dict, adaptiveDensity::meanType::arithmetic
        )
    ),
    hMin_(keywords::get<scalar>(dict, "hMin")),
    hMax_(keywords::get<scalar>(dict, "hMax")),
    interval_(keywords::getOrDefault<label>(dict, "interval", 1)),
    calls_(0)
{
    auto fail = [&](const char* what)
    {
        FatalIOErrorInFunction(dict) << what << exit(FatalIOError);
    };
    if (densityWeight && keywords::found(dict, "epsilon") && (epsilon_ < 0 || epsilon_ > 1))
    {
        fail("epsilon must be in [0, 1] (default 1/d)");
    }
    if (hMin_ <= 0 || hMax_ < hMin_) fail("need 0 < hMin <= hMax");
    if (h0_ < 0) fail("h0 must be positive (or absent: weights on the previous h)");
    if (interval_ < 1) fail("interval must be >= 1 (steps between adaptations)");

    const bool critical = skeleton::criticalOnly(dict, "critical");

    if (!keywords::found(dict, "skeleton"))
    {
        // The control model's particles and lengths come each step
        Info<< "    " << type() << ": kernels fitted at the control particles"
            << endl;
        return;
    }
    fileName dir =
        keywords::getOrDefault<fileName>(dict, "surfaceDir", "<constant>/triSurface");
    dir.expand();
    skeleton_.reset
    (
        new skeleton(skeletonModel::New(keywords::subDict(dict, "skeleton"), dir)->extract())
    );
    DynamicList<label> taken;
    for (const label c : skeleton_->selected(critical))
    {
        if (skeleton_->nodes()[c].contours.size()) taken.append(c);
    }
    nodes_.transfer(taken);
    if (nodes_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "the skeleton has no " << (critical ? "critical" : "")
            << " node with a contour"
            << " (a pathLine has none): contour weights need a surface"
            << exit(FatalIOError);
    }
    Info<< "    " << type() << ": " << nodes_.size() << " contour nodes of "
        << skeleton_->size() << endl;
}


Foam::smoothingLengthModels::contourDensity::contourDensity
(
    const dictionary& dict
)
:
    contourDensity(dict, true)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::smoothingLengthModels::contourDensity::contourWeights
(
    const skeleton& target,
    const labelList& nodes,
    const sphFluidState& s,
    const sphKernelTable& W
)
{
    vector normal(Zero);
    if (s.emptyDir >= 0) normal[s.emptyDir] = 1;
    pointField centres(nodes.size());
    forAll(nodes, k) centres[k] = target.nodes()[nodes[k]].position;

    // The control particles: the fluid particles nearest to the nodes
    const scalarField hc(s.h, s.nearest(centres));
    scalarField wc(nodes.size());
    forAll(nodes, k)
    {
        wc[k] = target.contourWeight(nodes[k], W.kappa*hc[k], 16, normal);
    }
    return blendedWeights(centres, hc, wc, s, W);
}


Foam::tmp<Foam::scalarField>
Foam::smoothingLengthModels::contourDensity::blendedWeights
(
    const pointField& centres,
    const scalarField& hc,
    const scalarField& wc,
    const sphFluidState& s,
    const sphKernelTable& W
)
{
    const label n = s.size();
    tmp<scalarField> tw(new scalarField(n, 1));
    scalarField& w = tw.ref();
    scalarField reach(n, Zero);
    forAll(centres, k)
    {
        const scalar W0 = W.W(0, hc[k]);
        forAll(s.x, i)
        {
            const scalar b = W.W(mag(s.x[i] - centres[k]), hc[k])/W0;
            if (b > reach[i])
            {
                reach[i] = b;
                w[i] = b*wc[k] + (1 - b);
            }
        }
    }
    return tw;
}


void Foam::smoothingLengthModels::contourDensity::setControl
(
    const pointField& x,
    const scalarField& h
)
{
    controlX_ = x;
    controlH_ = h;
}


void Foam::smoothingLengthModels::contourDensity::initialise(sphFluidState& s)
{
    if (epsilon_ < 0) epsilon_ = 1.0/s.nDim;
    calls_ = 0;
}


bool Foam::smoothingLengthModels::contourDensity::correct
(
    sphFluidState& s,
    const sphKernelTable& W,
    const densityFunction& density
)
{
    if (calls_++ % interval_) return false;

    // The seed: the densities of the previous step at the previous h (the
    // first call sums its own: the particles' density is not a summation
    // yet). With h0: a pilot at h0, as AKDE, so a short h cannot raise its
    // own density (the self term, m W(0, h) ~ h^-d) and shorten itself more
    if (!skeleton_ && controlX_.empty())
    {
        FatalErrorInFunction
            << type() << " without a skeleton fits the kernels at the control"
            << " particles: give a control model, or a skeleton" << exit(FatalError);
    }
    if (h0_ > 0) s.h = h0_;
    tmp<scalarField> trho;
    if (epsilon_ > 0)
    {
        trho =
            calls_ == 1 || h0_ > 0
          ? density(selector(), nullptr)
          : tmp<scalarField>(s.rho);
    }
    // At control particles: each fitted length h_c (the key frame's
    // contour) over the base length of its nearest fluid particle
    tmp<scalarField> wc;
    if (skeleton_)
    {
        wc = contourWeights(*skeleton_, nodes_, s, W);
    }
    else
    {
        const scalarField base(s.h, s.nearest(controlX_));
        wc = blendedWeights(controlX_, base, controlH_/base, s, W);
    }
    scalarField h(s.h*wc());
    if (epsilon_ > 0)
    {
        h *= adaptiveDensity::lambda(trho(), epsilon_, mean_, 0);
    }
    s.h = min(max(h, hMin_), hMax_);
    return true;
}


// ************************************************************************* //
