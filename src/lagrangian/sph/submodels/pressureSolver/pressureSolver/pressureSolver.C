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

#include "pressureSolver.H"
#include "keywords.H"
#include "sphCloud.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(pressureSolver, 0);
    defineRunTimeSelectionTable(pressureSolver, dictionary);
}


Foam::autoPtr<Foam::pressureSolver> Foam::pressureSolver::New(sphCloud& cloud)
{
    dictionary wcsph;
    wcsph.add("type", "wcsph");
    const dictionary& dict = cloud.dict();
    autoPtr<pressureSolver> solver
    (
        selectModel<pressureSolver>
        (
            keywords::found(dict, "pressureSolver") ? keywords::subDict(dict, "pressureSolver") : wcsph,
            "pressureSolver",
            cloud
        )
    );
    solver->start();
    return solver;
}
