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

#include "controlModel.H"
#include "keywords.H"
#include "readEnum.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(controlModel, 0);
    defineRunTimeSelectionTable(controlModel, dictionary);
}

const Foam::Enum<Foam::controlModel::interpretation>
Foam::controlModel::interpretationNames
({
    { interpretation::force, "force" },
    { interpretation::velocity, "velocity" },
});

const Foam::Enum<Foam::controlModel::lengthType>
Foam::controlModel::lengthTypeNames
({
    { lengthType::fixed, "fixed" },
    { lengthType::contour, "contour" },
    { lengthType::contourDensity, "contourDensity" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::controlModel::controlModel(const dictionary& dict, const fileName&)
:
    dict_(dict),
    interpretation_
    (
        readEnum(interpretationNames, "interpretation", dict, interpretation::force
        )
    ),
    attraction_(keywords::getOrDefault<scalar>(dict, "attraction", 0)),
    velocityGain_(keywords::getOrDefault<scalar>(dict, "velocityGain", 0)),
    strength_(keywords::getOrDefault<scalar>(dict, "strength", 0)),
    coverage_(keywords::getOrDefault<bool>(dict, "coverage", true)),
    coarse_(keywords::getOrDefault<bool>(dict, "coarse", false)),
    keepForces_(keywords::getOrDefault<bool>(dict, "keepForces", false)),
    length_
    (
        readEnum(lengthTypeNames, "length", dict, lengthType::contourDensity)
    ),
    epsilon_(keywords::getOrDefault<scalar>(dict, "epsilon", -1)),
    stretch_(keywords::getOrDefault<scalar>(dict, "stretch", 2))
{
    if (attraction_ < 0 || velocityGain_ < 0 || strength_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "attraction, velocityGain and strength must be >= 0"
            << exit(FatalIOError);
    }
    if (keywords::found(dict, "h") && keywords::get<scalar>(dict, "h") <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "h (the control kernel length) must be positive"
            << exit(FatalIOError);
    }
    if (keywords::found(dict, "epsilon") && (epsilon_ < 0 || epsilon_ > 1))
    {
        FatalIOErrorInFunction(dict)
            << "epsilon (the control lengths' density exponent) must be in"
            << " [0, 1] (default 1/d), not " << epsilon_ << exit(FatalIOError);
    }
    if (stretch_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "stretch must be >= 1 (h_c within [h0_c/stretch, h0_c stretch]),"
            << " not " << stretch_ << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::controlModel> Foam::controlModel::New
(
    const dictionary& cloudDict,
    const fileName& surfaceDir
)
{
    dictionary none;
    none.add("type", "none");
    return selectModel<controlModel>
    (
        keywords::found(cloudDict, "control") ? keywords::subDict(cloudDict, "control") : none,
        "control",
        surfaceDir
    );
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::controlModel::startAt(const sphFluidState& s, const pointField& p)
{
    const labelList nearest = s.nearest(p);
    origin_.setSize(p.size());
    forAll(p, c) origin_[c] = s.x[nearest[c]];
    h_.setSize(p.size(), defaultLength(s));
}


Foam::tmp<Foam::vectorField> Foam::controlModel::smoothedVelocity
(
    const sphFluidState& s,
    const sphKernelTable& W
) const
{
    const label n = s.size();
    tmp<vectorField> tv(new vectorField(n));
    vectorField& v = tv.ref();
    #pragma omp parallel for schedule(dynamic, 256)
    for (label i = 0; i < n; ++i)
    {
        scalar wSum = s.m[i]/s.rho[i]*W.W(0, s.h[i]);
        vector vSum = wSum*s.U[i];
        for (label k = s.fluidNbr.begin(i); k < s.fluidNbr.end(i); ++k)
        {
            const label j = s.fluidNbr[k];
            const scalar w = s.m[j]/s.rho[j]*W.W(mag(s.x[i] - s.x[j]), s.h[i], s.h[j]);
            wSum += w;
            vSum += w*s.U[j];
        }
        v[i] = vSum/wSum;
    }
    return tv;
}


const Foam::controlModel::weightLists& Foam::controlModel::weights
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const cellGrid& grid
) const
{
    // The grid was sorted when the lists were built; particles have moved
    // less than the lists' skin since
    const scalar margin = (s.listKappa - W.kappa)*max(s.h);
    weightLists& wl = weights_;
    wl.setSize(x_.size());
    const label nc = x_.size();
    #pragma omp parallel for schedule(dynamic, 1)
    for (label c = 0; c < nc; ++c)
    {
        const point& xc = x_[c];
        const scalar hc = h_[c];
        const scalar invW0 = 1/W.W(0, hc);
        // The cells scanned span a cube: most of its particles lie beyond
        // the support, rejected on the squared distance before a root
        const scalar r2Max = sqr(W.kappa*hc);
        wl[c].clear();
        grid.forEachNear
        (
            xc,
            W.kappa*hc + margin,
            [&](const label i)
            {
                const scalar r2 = magSqr(s.x[i] - xc);
                if (r2 >= r2Max) return;
                const scalar w = W.W(std::sqrt(r2), hc)*invW0;
                if (w > 0) wl[c].emplace_back(i, w);
            }
        );
    }
    return wl;
}


Foam::tmp<Foam::scalarField> Foam::controlModel::density
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const weightLists& wl
) const
{
    tmp<scalarField> trho(new scalarField(wl.size(), Zero));
    scalarField& rho = trho.ref();
    forAll(wl, c)
    {
        const scalar W0 = W.W(0, h_[c]);
        for (const auto& [i, w] : wl[c]) rho[c] += s.m[i]*w*W0;
    }
    return trho;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::controlModel::adaptLengths
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const cellGrid& grid
)
{
    if (length_ != lengthType::contourDensity || x_.empty()) return;
    const scalar epsilon = epsilon_ < 0 ? 1.0/s.nDim : epsilon_;
    const scalar rhoG = average(s.rho);
    const scalarField rhoC(density(s, W, weights(s, W, grid)));
    // An empty kernel takes the longest length (rho_c -> 0: w_d -> inf)
    const scalarField wd(pow(max(rhoC/rhoG, VSMALL), -epsilon));
    h_ *= min(max(wd, 1/stretch_), stretch_);
}


void Foam::controlModel::addAccelerations
(
    sphFluidState& s,
    const sphKernelTable& W,
    const cellGrid& grid,
    const scalar rho0
) const
{
    const weightLists& wl = weights(s, W, grid);
    // Coverage of each control particle by the fluid
    scalarField k(x_.size(), 1);
    if (coverage_ && attraction_ > 0)
    {
        k = 1 - min(density(s, W, wl)/rho0, scalar(1));
    }
    tmp<vectorField> tv;
    if (coarse_ && velocityGain_ > 0) tv = smoothedVelocity(s, W);
    const vectorField& v = coarse_ && velocityGain_ > 0 ? tv() : s.U;
    // Serial, in a fixed order: the sums are the same bit for bit each run
    forAll(wl, c)
    {
        for (const auto& [i, w] : wl[c])
        {
            const vector d = x_[c] - s.x[i];
            const scalar r = mag(d);
            if (r > VSMALL) s.a[i] += attraction_*k[c]*w*d/r;
            s.a[i] += velocityGain_*w*(U_[c] - v[i]);
        }
    }
}


void Foam::controlModel::constrainVelocities
(
    sphFluidState& s,
    const sphKernelTable& W,
    const cellGrid& grid,
    const scalar lastKick,
    const vector& g
) const
{
    const label n = s.size();
    const scalar k = keepForces_ ? lastKick : 0;
    scalarField wSum(n, Zero);
    vectorField wU(n, Zero);
    const weightLists& wl = weights(s, W, grid);
    forAll(wl, c)
    {
        for (const auto& [i, w] : wl[c])
        {
            wSum[i] += w;
            wU[i] += w*U_[c];
        }
    }
    tmp<vectorField> tv;
    if (coarse_) tv = smoothedVelocity(s, W);
    for (label i = 0; i < n; ++i)
    {
        if (wSum[i] <= 0) continue;
        const scalar si = min(strength_*wSum[i], scalar(1));
        const vector vbar = wU[i]/wSum[i] + k*(s.a[i] - g);
        s.U[i] += si*(vbar - (coarse_ ? tv()[i] : s.U[i]));
    }
}


// ************************************************************************* //
