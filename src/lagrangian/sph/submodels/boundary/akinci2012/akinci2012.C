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

#include "akinci2012.H"
#include "keywords.H"
#include "wallSampler.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace boundaryModels
{
    defineTypeNameAndDebug(akinci2012, 0);
    addToRunTimeSelectionTable(boundaryModel, akinci2012, dictionary);
}
}


Foam::boundaryModels::akinci2012::akinci2012
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    boundaryParticleModel(dict, mesh),
    psiFactor_(keywords::getOrDefault<scalar>(dict, "psiFactor", 0))
{}


void Foam::boundaryModels::akinci2012::initialise
(
    sphFluidState& s,
    const sphKernelTable& W,
    const scalar fluidSpacing,
    const scalar rho0
)
{
    const scalar dx = spacing(fluidSpacing);
    checkMemory(dx, 0, s.nDim);
    setParticles(s, wallSampler::sample(mesh_, dx, s.emptyDir, s.midPlane));
    const scalar h = s.hb.size() ? s.hb[0] : gMax(SubList<scalar>(s.h, s.size()));

    neighbourList self;
    grid_.neighbours(s.xb, s.hb, s.xb, s.hb, sphKernel::kappa, false, self);
    s.mb.setSize(s.xb.size());
    forAll(s.xb, b)
    {
        scalar sumW = 0;
        for (label k = self.begin(b); k < self.end(b); ++k)
        {
            sumW += W.W(mag(s.xb[b] - s.xb[self[k]]), h);
        }
        s.mb[b] = rho0/sumW;
    }

    const scalar gamma =
        psiFactor_ > 0 ? psiFactor_ : restCalibration(W, fluidSpacing, dx, h, s.nDim);
    s.mb *= gamma;
    Info<< "    akinci2012: " << s.xb.size() << " boundary particles, spacing "
        << dx << ", volume factor " << gamma << endl;
}


Foam::scalar Foam::boundaryModels::akinci2012::restCalibration
(
    const sphKernelTable& W,
    const scalar dx,
    const scalar dxb,
    const scalar h,
    const label nDim
)
{
    // A lattice particle half a spacing from a flat wall y = 0
    const label n = label(ceil(sphKernel::kappa*h/min(dx, dxb))) + 1;
    const label nk = nDim == 3 ? n : 0;
    const point t(0, 0.5*dx, 0);
    scalar full = 0, half = 0, wallAtT = 0, wallAtWall = 0;
    for (label i = -n; i <= n; ++i)
    {
        for (label k = -nk; k <= nk; ++k)
        {
            for (label j = -n; j <= n; ++j)
            {
                const point p(i*dx, j*dx, k*dx);
                full += W.W(mag(p), h);
                if (j >= 0) half += W.W(mag(p + point(0, 0.5*dx, 0) - t), h);
            }
            const point b(i*dxb, 0, k*dxb);
            wallAtT += W.W(mag(b - t), h);
            wallAtWall += W.W(mag(b), h);
        }
    }
    return (1 - half/full)/(wallAtT/wallAtWall);
}


void Foam::boundaryModels::akinci2012::addAcceleration
(
    const sphFluidState& s,
    const sphKernelTable& W,
    vectorField& a,
    const bool
) const
{
    // No wall pressure of its own (the fluid's, mirrored): one form only
    addWallSums
    (
        s, a,
        [&](label i, label b, const vector& rib, scalar r, scalar hi, scalar hb)
        {
            return -s.mb[b]*s.p[i]/sqr(s.rho[i])*W.dWdr(r, hi, hb)/r*corrected(s, i, rib);
        }
    );
}
