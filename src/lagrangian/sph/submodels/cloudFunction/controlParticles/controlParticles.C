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

#include "controlParticles.H"
#include "sphCloud.H"
#include "controlModel.H"
#include "passiveParticleCloud.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    namespace cloudFunctions
    {
        defineTypeNameAndDebug(controlParticles, 0);
        addNamedToRunTimeSelectionTable(cloudFunction, controlParticles, dictionary, controlParticles);
    }
}


Foam::cloudFunctions::controlParticles::controlParticles
(
    const dictionary& dict,
    const sphCloud& cloud
)
:
    cloudFunction(dict, cloud)
{}


void Foam::cloudFunctions::controlParticles::write() const
{
    const controlModel& c = cloud_.control();
    if (!c.active()) return;

    const fvMesh& mesh = cloud_.mesh();
    passiveParticleCloud cloud(mesh, cloud_.name() + "Control", IDLList<passiveParticle>());
    DynamicList<label> in;
    forAll(c.positions(), k)
    {
        const label celli = cloud_.neighbourhood().findCell(c.positions()[k]);
        if (celli < 0) continue;
        cloud.addParticle(new passiveParticle(mesh, c.positions()[k], celli));
        in.append(k);
    }
    if (in.size() < c.positions().size())
    {
        WarningInFunction
            << c.positions().size() - in.size() << " control particles outside"
            << " the mesh at time " << mesh.time().timeName()
            << " are not written" << endl;
    }
    auto write = [&](const word& field, const auto& values)
    {
        using T = typename std::decay<decltype(values[0])>::type;
        IOField<T> f(cloud.fieldIOobject(field, IOobject::NO_READ), Field<T>(values, in));
        f.write();
    };
    cloud.write();
    write("U", c.velocities());
    write("h", c.lengths());
}
