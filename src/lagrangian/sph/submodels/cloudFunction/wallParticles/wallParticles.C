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

#include "wallParticles.H"
#include "sphCloud.H"
#include "wallCloudWriter.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    namespace cloudFunctions
    {
        defineTypeNameAndDebug(wallParticles, 0);
        addNamedToRunTimeSelectionTable(cloudFunction, wallParticles, dictionary, wallParticles);
    }
}


Foam::cloudFunctions::wallParticles::wallParticles
(
    const dictionary& dict,
    const sphCloud& cloud
)
:
    cloudFunction(dict, cloud)
{}


Foam::cloudFunctions::wallParticles::~wallParticles() = default;


void Foam::cloudFunctions::wallParticles::write() const
{
    const sphFluidState& s = cloud_.state();
    if (returnReduce(s.xb.empty(), andOp<bool>())) return;
    if (!writer_.valid()) writer_.reset(new wallCloudWriter(cloud_.mesh(), s.xb));
    HashTable<const scalarField*> scalars;
    scalars.set("mass", &s.mb);
    scalars.set("h", &s.hb);
    scalars.set("p", &s.pb);
    scalars.set("rho", &s.rhob);
    HashTable<const vectorField*> vectors;
    vectors.set("Uw", &s.Uw);
    writer_->write(cloud_.name() + "Walls", scalars, vectors);
}
