/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Application
    targetMetrics

Description
    How well a controlled cloud takes its key-frame targets, at every
    selected time: the target is the first frame of system/targetMetricsDict
    whose time is not before the time (after the last frame, the last):

        cloud   sph;
        frames  ({ time 1; surface sphere.stl; } { time 2; surface torus.stl; });
        rho0    1000;

    Per time: the fraction of the fluid inside the target (targetSurface's
    CGAL inside test), the mean distance of the fluid to the target (0 for
    a particle inside), the coverage (the fraction of sample points inside the target,
    on a lattice at the fluid's mean spacing in the run's plane, with a
    fluid particle within that spacing), the largest compression
    max(rho/rho0 - 1), the kinetic energy, the mean compression max(rho/rho0 - 1, 0) (the
    free surface's density deficit left out), and
    the inside fraction and coverage of the frame last passed (how well a
    shape holds after its time). Prints a table and writes
    postProcessing/targetMetrics/<cloud>.dat once every time is read (a
    failed run writes nothing).

Usage
    targetMetrics [-time ranges]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "keywords.H"
#include "inputScan.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "targetSurface.H"
#include "timeSelector.H"
#include "OFstream.H"
#include "OStringStream.H"

int main(int argc, char *argv[])
{
    argList::addNote("Fraction inside, distance and coverage of key-frame targets");
    timeSelector::addOptions();
    // Serial only: each processor would see a part of the case alone
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    instantList times = timeSelector::select0(runTime, args);
    #include "createMesh.H"

    inputScan::file(runTime.path()/runTime.system()/"targetMetricsDict");
    const IOdictionary dict
    (
        IOobject
        (
            "targetMetricsDict", runTime.system(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    const word cloudName(keywords::getOrDefault<word>(dict, "cloud", "sph"));
    const scalar rho0 = keywords::get<scalar>(dict, "rho0");
    if (!(rho0 > 0))
    {
        FatalIOErrorInFunction(dict)
            << "rho0 " << rho0 << " must be positive (the fluid's rest density,"
            << " kg/m^3)" << exit(FatalIOError);
    }
    const List<dictionary> frameDicts(keywords::dictList(dict, "frames"));
    if (frameDicts.empty())
    {
        FatalIOErrorInFunction(dict)
            << "frames: give at least one { time ..; surface ..; }" << exit(FatalIOError);
    }
    scalarList frameTime(frameDicts.size());
    PtrList<targetSurface> target(frameDicts.size());
    forAll(frameDicts, f)
    {
        frameTime[f] = keywords::get<scalar>(frameDicts[f], "time");
        if (f && frameTime[f] <= frameTime[f - 1])
        {
            FatalIOErrorInFunction(dict)
                << "frames: times must increase" << exit(FatalIOError);
        }
    }
    forAll(frameDicts, f)
    {
        target.set
        (
            f,
            new targetSurface
            (
                runTime.path()/runTime.constant()/"triSurface"
               /keywords::get<fileName>(frameDicts[f], "surface"),
                frameDicts[f], "surface"
            )
        );
        keywords::check(frameDicts[f]);
    }
    keywords::check(dict);

    // The run's plane (2D: the empty direction is held at mid-plane)
    label emptyDir = -1;
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh.solutionD()[d] < 0) emptyDir = d;
    }
    const scalar zMid =
        emptyDir >= 0 ? 0.5*(mesh.bounds().min()[emptyDir] + mesh.bounds().max()[emptyDir]) : 0;

    // The rows are kept until every time is read: a failed read (a time
    // without the cloud's fields) leaves no output folder behind
    OStringStream out;
    out << "# time frame inside meanDistance coverage densityError KE"
        << " meanDensityError passedFrame insidePassed coveragePassed" << nl;
    Info<< "    time  frame  inside  distance  coverage  rho error        KE"
        << "  passed  inside  coverage" << nl;

    for (const instant& inst : times)
    {
        runTime.setTime(inst, 0);
        passiveParticleCloud cloud(mesh, cloudName);
        if (!cloud.size()) continue;
        const IOField<scalar> rho(cloud.fieldIOobject("rho", IOobject::MUST_READ));
        const IOField<scalar> m(cloud.fieldIOobject("mass", IOobject::MUST_READ));
        const IOField<vector> U(cloud.fieldIOobject("U", IOobject::MUST_READ));

        label f = 0;
        while (f + 1 < frameTime.size() && frameTime[f] < inst.value() - SMALL) ++f;
        // The frame last passed (at or before this time; before the
        // first, the first), for how well a shape holds after its time
        label fp = f;
        while (fp > 0 && frameTime[fp] > inst.value() + SMALL) --fp;

        pointField x(cloud.size());
        label i = 0;
        for (const passiveParticle& p : cloud) x[i++] = p.position();

        // Inside fraction, mean distance and coverage against one target
        const label nD = emptyDir >= 0 ? 2 : 3;
        const scalar spacing = Foam::pow(average(m/rho), 1.0/nD);
        auto measure = [&](const targetSurface& S)
        {
            label nInside = 0, nOut = 0;
            scalar dOut = 0;
            forAll(x, k)
            {
                if (S.inside(x[k])) { ++nInside; }
                else { ++nOut; dOut += mag(S.signedDistance(x[k])); }
            }

            // Coverage: lattice points inside the target at the fluid's spacing
            const boundBox bb = S.bounds();
            label nSample = 0, nCovered = 0;
            for (scalar a = bb.min().x(); a <= bb.max().x(); a += spacing)
            for (scalar b = bb.min().y(); b <= bb.max().y(); b += spacing)
            for (scalar c = (emptyDir == 2 ? zMid : bb.min().z()); c <= (emptyDir == 2 ? zMid : bb.max().z()); c += spacing)
            {
                const point p(a, b, c);
                if (!S.inside(p)) continue;
                ++nSample;
                for (const point& q : x)
                {
                    if (magSqr(q - p) < sqr(spacing)) { ++nCovered; break; }
                }
            }
            return FixedList<scalar, 3>
            ({
                scalar(nInside)/x.size(),
                nOut ? dOut/x.size() : 0,
                nSample ? scalar(nCovered)/nSample : 0
            });
        };
        const FixedList<scalar, 3> next = measure(target[f]);
        const FixedList<scalar, 3> passed = fp == f ? next : measure(target[fp]);

        scalar err = 0, meanErr = 0, ke = 0;
        forAll(rho, k)
        {
            err = max(err, rho[k]/rho0 - 1);
            meanErr += max(rho[k]/rho0 - 1, scalar(0))/rho.size();
            ke += 0.5*m[k]*magSqr(U[k]);
        }
        out << inst.value() << ' ' << f << ' ' << next[0] << ' ' << next[1] << ' '
            << next[2] << ' ' << err << ' ' << ke << ' ' << meanErr << ' ' << fp
            << ' ' << passed[0] << ' ' << passed[2] << nl;
        Info<< "  " << inst.name() << "  " << f << "  " << next[0] << "  " << next[1]
            << "  " << next[2] << "  " << err << "  " << ke << "  " << fp << "  "
            << passed[0] << "  " << passed[2] << nl;
    }
    const fileName outDir(runTime.path()/"postProcessing"/"targetMetrics");
    mkDir(outDir);
    OFstream file(outDir/(cloudName + ".dat"));
    file << out.str().c_str();
    if (!file.good())
    {
        FatalErrorInFunction
            << "cannot write " << file.name() << exit(FatalError);
    }
    Info<< nl << "Wrote " << file.name() << nl << "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
