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

#include "cloudProbes.H"
#include "addToRunTimeSelectionTable.H"
#include "keywords.H"
#include "sphCloud.H"
#include "sphKernel.H"
#include "OSspecific.H"
#include "IOmanip.H"

namespace Foam
{
    namespace cloudFunctions
    {
        defineTypeNameAndDebug(cloudProbes, 0);
        addNamedToRunTimeSelectionTable(cloudFunction, cloudProbes, dictionary, probes);
    }
}


Foam::cloudFunctions::cloudProbes::cloudProbes
(
    const dictionary& dict,
    const sphCloud& cloud
)
:
    cloudFunction(dict, cloud),
    name_(dict.dictName())
{
    points_ = keywords::get<pointField>(dict, "probeLocations");
    fields_ = keywords::getOrDefault<wordList>(dict, "fields", wordList({"p"}));
    const wordList valid({"p", "rho", "U"});
    for (const word& f : fields_)
    {
        if (!valid.found(f))
        {
            FatalIOErrorInFunction(dict)
                << "fields: " << f << " is not a cloud field (valid: "
                << valid << ")" << exit(FatalIOError);
        }
    }
    const boundBox& bb = cloud.mesh().bounds();
    forAll(points_, i)
    {
        if (!bb.contains(points_[i]))
        {
            FatalIOErrorInFunction(dict)
                << "probeLocations: probe " << i << " at " << points_[i]
                << " is outside the mesh " << bb << exit(FatalIOError);
        }
    }
}


void Foam::cloudFunctions::cloudProbes::open()
{
    // Parallel: every processor sums, the master writes
    if (!Pstream::master() || points_.empty()) return;
    const Time& time = cloud_.mesh().time();
    const fileName dir = time.globalPath()/"postProcessing"/name_/time.timeName();
    mkDir(dir);
    for (const word& f : fields_)
    {
        files_.append(new OFstream(dir/f));
        OFstream& os = files_.last();
        forAll(points_, i)
        {
            os  << "# Probe " << i << ' ' << points_[i] << nl;
        }
        os  << '#' << setw(16) << "Probe";
        forAll(points_, i) os << ' ' << setw(16) << i;
        os  << nl << '#' << setw(16) << "Time" << endl;
    }
}


void Foam::cloudFunctions::cloudProbes::interpolate
(
    const sphFluidState& s,
    const sphKernelTable& W,
    const pointField& points,
    scalarField& p,
    scalarField& rho,
    vectorField& U,
    scalarField& weight
)
{
    const label n = s.size(), np = points.size();
    p.setSize(np, 0);
    rho.setSize(np, 0);
    U.setSize(np, Zero);
    weight.setSize(np, 0);
    // The sums over this processor's particles, then over all
    scalarField sums(6*np, Zero);
    for (label k = 0; k < np; ++k)
    {
        scalar sw = 0, sp = 0, srho = 0, ux = 0, uy = 0, uz = 0;
        #pragma omp parallel for schedule(static) reduction(+: sw, sp, srho, ux, uy, uz)
        for (label j = 0; j < n; ++j)
        {
            const scalar r = mag(points[k] - s.x[j]);
            if (r >= sphKernel::kappa*s.h[j]) continue;
            const scalar w = s.m[j]/s.rho[j]*W.W(r, s.h[j]);
            sw += w;
            sp += w*s.p[j];
            srho += w*s.rho[j];
            ux += w*s.U[j].x();
            uy += w*s.U[j].y();
            uz += w*s.U[j].z();
        }
        const scalar v[6] = {sw, sp, srho, ux, uy, uz};
        for (label c = 0; c < 6; ++c) sums[6*k + c] = v[c];
    }
    reduce(sums, sumOp<scalarField>());
    for (label k = 0; k < np; ++k)
    {
        const scalar sw = sums[6*k];
        weight[k] = sw;
        if (sw > 0)
        {
            p[k] = sums[6*k + 1]/sw;
            rho[k] = sums[6*k + 2]/sw;
            U[k] = vector(sums[6*k + 3], sums[6*k + 4], sums[6*k + 5])/sw;
        }
    }
}


void Foam::cloudFunctions::cloudProbes::postStep(const pressureSolver&)
{
    scalarField p, rho, w;
    vectorField U;
    interpolate(cloud_.state(), cloud_.kernelTable(), points_, p, rho, U, w);
    if (!Pstream::master()) return;
    const word t = cloud_.mesh().time().timeName();
    forAll(fields_, f)
    {
        OFstream& os = files_[f];
        os  << setw(17) << t;
        forAll(points_, i)
        {
            os  << ' ' << setw(16);
            if (fields_[f] == "p") os << p[i];
            else if (fields_[f] == "rho") os << rho[i];
            else os << U[i];
        }
        // A line per step, flushed: a run cut off keeps every step written
        os  << endl;
    }
}
