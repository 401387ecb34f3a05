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

#include "incompressibleSolver.H"
#include "keywords.H"
#include "sphCloud.H"
#include "smoothingLengthModel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::incompressibleSolver::incompressibleSolver
(
    const word& name,
    const dictionary& dict,
    sphCloud& cloud
)
:
    pressureSolver(dict, cloud),
    name_(name),
    limits_(dict),
    referenceSpeed_(0),
    maxCompression_(keywords::getOrDefault<scalar>(dict, "maxCompression", 0))
{
    if (!(maxCompression_ >= 0 && maxCompression_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "maxCompression " << maxCompression_ << " must be in [0, 1)"
            << " (max(rho/rho0 - 1) above which the step shrinks in"
            << " proportion; 0: off)" << exit(FatalIOError);
    }
    // A fluid at rest has no flow speed to limit its first steps, yet its
    // pressure must be built by the solve; falling from the top of the
    // mesh is as fast as gravity can make it (the mesh, not the particles:
    // a restart takes the same steps)
    const vector& g = cloud.g();
    const scalar H = mag(g) > 0 ? mag(cloud.neighbourhood().domain().span() & (g/mag(g))) : 0;
    referenceSpeed_ =
        keywords::getOrDefault<scalar>(dict, "referenceSpeed", sqrt(2*mag(g)*H));
    if (!(referenceSpeed_ >= 0 && referenceSpeed_ < 1e4))
    {
        FatalIOErrorInFunction(dict)
            << "referenceSpeed " << referenceSpeed_ << " must be in [0, 1e4) m/s"
            << " (default sqrt(2 |g| H), H the mesh's height along g: the"
            << " flow CFL's speed is at least this; 0: the flow's alone)"
            << exit(FatalIOError);
    }
    const dictionary& cd = cloud.dict();
    // WCSPH's forms, where a case gives them (a dam-break template serves
    // every solver): this solver sums the density, and its operators are
    // those of the symmetric (monaghan) pressure gradient
    for
    (
        const std::pair<const char*, const char*> form
      : {std::make_pair("density", "summation"), std::make_pair("pressureGradient", "monaghan")}
    )
    {
        if (!keywords::found(cd, form.first)) continue;
        const word given = keywords::get<word>(cd, form.first);
        if (given != form.second)
        {
            FatalIOErrorInFunction(cd)
                << form.first << ' ' << given << ": pressureSolver " << name
                << " takes " << form.first << ' ' << form.second << " (valid: "
                << form.second << "; the others are wcsph's)"
                << exit(FatalIOError);
        }
    }
    if (cloud.smoothingLength().conservative())
    {
        FatalIOErrorInFunction(keywords::subDict(cd, "smoothingLength"))
            << "type " << cloud.smoothingLength().type()
            << ": pressureSolver " << name << " does not carry grad-h's Omega"
            << " terms into its operators (valid with " << name << ": fixed,"
            << " adaptiveDensity, contour, contourDensity)" << exit(FatalIOError);
    }
    // A step of the flow CFL moves the fastest particle CFL h, past any
    // skin below 2 CFL: the lists are rebuilt every step (755 of 759 steps
    // at skin 0.1, 744 at 0.35: dam break a/80, dfsph), so a skin only adds
    // pairs to every pass (skin 0: 14.4 s against 17.1 s there)
    cloud.defaultNeighbourSkin(0);
    // WCSPH's blocks: the rest density is all an incompressible solver
    // takes from the equation of state, and it steps itself. Said, so that
    // c0 there is not mistaken for this solver's
    for (const word key : {"equationOfState", "integrator"})
    {
        if (keywords::findDict(cd, key))
        {
            keywords::markWhole(cd, key);
            Info<< "    pressureSolver " << name << ": " << key << " is WCSPH's;"
                << " only its rho0 is used here" << endl;
        }
    }
    if (keywords::found(dict, "c0"))
    {
        cloud.setSoundSpeed(keywords::get<scalar>(dict, "c0"));
    }
    else if (cloud.viscous().artificial())
    {
        FatalIOErrorInFunction(dict)
            << "c0: artificial viscosity's alpha c0 mu term needs a sound"
            << " speed, which " << name << " does not have: give c0 here (a WCSPH"
            << " run's c0 gives it the same dissipation) or use laminar"
            << " viscosity" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::incompressibleSolver::maxDeltaT() const
{
    scalar dt =
        limits_.maxDeltaT
        (
            cloud_.state(), 0, cloud_.viscous().nuStep(), referenceSpeed_
        );
    // The solve is linear in the step's motion: where the density after
    // the drift overshoots it (an impact), a shorter step follows it. From
    // the density the particles have now, so a restart takes the same step
    if (maxCompression_ > 0)
    {
        const scalar c = cloud_.maxDensityError();
        if (c > maxCompression_) dt *= maxCompression_/c;
    }
    return dt;
}


void Foam::incompressibleSolver::describeStep(Ostream& os) const
{
    os  << ", CFL " << limits_.CFL() << " (speed at least referenceSpeed "
        << referenceSpeed_ << ")";
    if (maxCompression_ > 0) os << ", maxCompression " << maxCompression_;
    os  << ", neighbourSkin " << cloud_.neighbourSkin() << endl;
}
