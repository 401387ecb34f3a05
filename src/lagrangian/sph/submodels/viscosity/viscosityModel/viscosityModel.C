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

#include "viscosityModel.H"
#include "keywords.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(viscosityModel, 0);
    defineRunTimeSelectionTable(viscosityModel, dictionary);
}


Foam::autoPtr<Foam::viscosityModel> Foam::viscosityModel::New
(
    const dictionary& dict
)
{
    return selectModel<viscosityModel>(dict, "viscosity");
}


Foam::PtrList<Foam::viscosityModel> Foam::viscosityModel::NewList
(
    const dictionary& viscosityDict
)
{
    PtrList<viscosityModel> models;
    auto add = [&](const dictionary& d)
    {
        autoPtr<viscosityModel> m(New(d));
        if (m->active()) models.append(m.ptr());
    };

    if (keywords::found(viscosityDict, "type"))
    {
        add(viscosityDict);
    }
    else
    {
        for (const entry& e : viscosityDict)
        {
            keywords::mark(viscosityDict, e.keyword());
            if (!e.isDict())
            {
                FatalIOErrorInFunction(viscosityDict)
                    << "entry " << e.keyword() << " is not a model dictionary;"
                    << " give `type` or named sub-dictionaries with a `type`"
                    << exit(FatalIOError);
            }
            add(e.dict());
        }
    }
    return models;
}
