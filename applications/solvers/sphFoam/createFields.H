#include "readGravitationalAcceleration.H"

const word cloudName(args.getOrDefault<word>("cloud", "sph"));

Info<< "Constructing SPH cloud " << cloudName << nl << endl;
sphCloud cloud(cloudName, mesh, g.value());

// deltaT is the first step and maxDeltaT caps the adaptive one
const scalar maxDeltaT =
    runTime.controlDict().getOrDefault<scalar>
    (
        "maxDeltaT", runTime.controlDict().get<scalar>("deltaT")
    );
const label reportInterval =
    runTime.controlDict().getOrDefault<label>("reportInterval", 1);

// A step at or below minDeltaT (or not a number) means the run has become
// unstable: stop with the last written time as the last good state
const scalar minDeltaT =
    runTime.controlDict().getOrDefault<scalar>("minDeltaT", 0);
