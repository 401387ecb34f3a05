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

#include "adami2012.H"
#include "wallSampler.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace boundaryModels
{
    defineTypeNameAndDebug(adami2012, 0);
    addToRunTimeSelectionTable(boundaryModel, adami2012, dictionary);
}
}


Foam::boundaryModels::adami2012::adami2012
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    boundaryParticleModel(dict, mesh)
{}


void Foam::boundaryModels::adami2012::initialise
(
    sphFluidState& s,
    const sphKernelTable& W,
    const scalar fluidSpacing,
    const scalar rho0
)
{
    const scalar dx = spacing(fluidSpacing);
    const scalar h = gMax(SubList<scalar>(s.h, s.size()));
    const scalar support = sphKernel::kappa*h;
    checkMemory(dx, support, s.nDim);
    setParticles(s, wallSampler::layers(mesh_, dx, support, s.emptyDir, s.midPlane));

    // Dummy particles carry the fluid's lattice mass, scaled to their spacing
    s.mb.setSize(s.xb.size(), gAverage(s.m)*pow(dx/fluidSpacing, s.nDim));
    s.pb.setSize(s.xb.size(), Zero);
    s.rhob.setSize(s.xb.size(), rho0);

    Info<< "    adami2012: " << s.xb.size() << " dummy particles in layers "
        << support << " thick, spacing " << dx << endl;
}


void Foam::boundaryModels::adami2012::findNeighbours(sphFluidState& s) const
{
    boundaryParticleModel::findNeighbours(s);

    // Transpose to boundary -> fluid for the pressure extrapolation
    const label nb = s.xb.size();
    bStart_.setSize(nb + 1);
    bStart_ = 0;
    for (label k = 0; k < s.wallNbr.nPairs(); ++k) ++bStart_[s.wallNbr[k] + 1];
    for (label b = 0; b < nb; ++b) bStart_[b + 1] += bStart_[b];
    bFluid_.setSize(s.wallNbr.nPairs());
    labelList fill(SubList<label>(bStart_, nb));
    // Every fluid entry, ghosts too: a wall by a cyclic plane sees the
    // fluid's images
    for (label i = 0; i < s.wallNbr.size(); ++i)
    {
        for (label k = s.wallNbr.begin(i); k < s.wallNbr.end(i); ++k)
        {
            bFluid_[fill[s.wallNbr[k]]++] = i;
        }
    }
}


void Foam::boundaryModels::adami2012::correct
(
    sphFluidState& s,
    const sphKernelTable& W,
    const equationOfState* eos,
    const vector& g,
    const bool clamp
) const
{
    const label nb = s.xb.size();
    #pragma omp parallel for schedule(static)
    for (label b = 0; b < nb; ++b)
    {
        scalar sumP = 0;
        vector sumRhoR(Zero);
        const scalar sumW = sumFluid
        (
            s, W, b,
            [&](label f, scalar w, const vector& r)
            {
                sumP += s.p[f]*w;
                sumRhoR += s.rho[f]*w*r;
            }
        );
        // Clamped like the fluid: a wall never pulls on the fluid
        const scalar pb = sumW > 0 ? (sumP + (g & sumRhoR))/sumW : 0;
        s.pb[b] = clamp ? max(pb, scalar(0)) : pb;
        if (eos) s.rhob[b] = eos->density(s.pb[b]);
    }
}


Foam::scalar Foam::boundaryModels::adami2012::wallPressureStencil
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const label b,
    const vector& g,
    const std::function<void(label, scalar)>& visit
) const
{
    vector sumRhoR(Zero);
    const scalar sumW = sumFluid
    (
        s, W, b,
        [&](label f, scalar w, const vector& r) { sumRhoR += s.rho[f]*w*r; }
    );
    if (!(sumW > 0)) return 0;
    sumFluid
    (
        s, W, b,
        [&](label f, scalar w, const vector&) { visit(f, w/sumW); }
    );
    return (g & sumRhoR)/sumW;
}


void Foam::boundaryModels::adami2012::addAcceleration
(
    const sphFluidState& s,
    const sphKernelTable& W,
    vectorField& a,
    const bool difference
) const
{
    if (difference)
    {
        addWallSums
        (
            s, a,
            [&](label i, label b, const vector& rib, scalar r, scalar hi, scalar hb)
            {
                return
                   -s.mb[b]*(s.pb[b] - s.p[i])/(s.rho[i]*s.rhob[b])
                   *W.dWdr(r, hi, hb)/r*corrected(s, i, rib);
            }
        );
        return;
    }
    addWallSums
    (
        s, a,
        [&](label i, label b, const vector& rib, scalar r, scalar hi, scalar hb)
        {
            return
               -s.mb[b]*(s.p[i]/sqr(s.rho[i]) + s.pb[b]/sqr(s.rhob[b]))
               *W.dWdr(r, hi, hb)/r*corrected(s, i, rib);
        }
    );
}


void Foam::boundaryModels::adami2012::dummyVelocity
(
    const sphFluidState& s,
    const sphKernelTable& W,
    vectorField& Ub
) const
{
    const label nb = s.xb.size();
    Ub.setSize(nb);
    #pragma omp parallel for schedule(static)
    for (label b = 0; b < nb; ++b)
    {
        vector sumU(Zero);
        const scalar sumW = sumFluid
        (
            s, W, b,
            [&](label f, scalar w, const vector&) { sumU += w*s.U[f]; }
        );
        // No fluid in reach: no pair uses it; the wall's own velocity
        Ub[b] = sumW > 0 ? 2*s.Uw[b] - sumU/sumW : s.Uw[b];
    }
}
