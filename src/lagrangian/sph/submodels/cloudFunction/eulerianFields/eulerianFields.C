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

#include "eulerianFields.H"
#include "sphCloud.H"
#include "sphKernelTable.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    namespace cloudFunctions
    {
        defineTypeNameAndDebug(eulerianFields, 0);
        addNamedToRunTimeSelectionTable(cloudFunction, eulerianFields, dictionary, eulerianFields);
    }
}


Foam::cloudFunctions::eulerianFields::eulerianFields
(
    const dictionary& dict,
    const sphCloud& cloud
)
:
    cloudFunction(dict, cloud)
{}


void Foam::cloudFunctions::eulerianFields::write() const
{
    const fvMesh& mesh = cloud_.mesh();
    const volVectorField::Internal& C = mesh.C();
    auto field = [&](const word& name, const dimensionSet& dims, auto zero)
    {
        using FieldType = GeometricField
        <
            decltype(zero), fvPatchField, volMesh
        >;
        return tmp<FieldType>::New
        (
            IOobject
            (
                name, mesh.time().timeName(), mesh,
                IOobject::NO_READ, IOobject::NO_WRITE
            ),
            mesh,
            dimensioned<decltype(zero)>("zero", dims, zero)
        );
    };
    tmp<volScalarField> talpha = field("alpha." + cloud_.name(), dimless, scalar(0));
    tmp<volVectorField> tU = field("U." + cloud_.name(), dimVelocity, vector::zero);
    tmp<volScalarField> tp = field("p." + cloud_.name(), dimPressure, scalar(0));
    scalarField& alpha = talpha.ref().primitiveFieldRef();
    vectorField& U = tU.ref().primitiveFieldRef();
    scalarField& p = tp.ref().primitiveFieldRef();

    const sphFluidState& s = cloud_.state();
    const sphKernelTable& W = cloud_.kernelTable();
    const sphNeighbourhood& near = cloud_.neighbourhood();
    // The particles have moved less than the lists' skin since the sort
    // (h over all processors: one may own no particles)
    const scalar reach = s.listKappa*sphNeighbourhood::maxH(s);
    #pragma omp parallel for schedule(static)
    for (label celli = 0; celli < mesh.nCells(); ++celli)
    {
        const point& c = C[celli];
        scalar a = 0, pc = 0;
        vector Uc(Zero);
        const auto add = [&](const label j)
        {
            const scalar w = s.m[j]/s.rho[j]*W.W(mag(c - s.x[j]), s.h[j]);
            a += w;
            Uc += w*s.U[j];
            pc += w*s.p[j];
        };
        // The ghosts too: periodic images and other processors' particles
        near.forEachNear(s, c, reach, add);
        alpha[celli] = min(a, scalar(1));
        if (a > SMALL)
        {
            U[celli] = Uc/a;
            p[celli] = pc/a;
        }
    }
    talpha().write();
    tU().write();
    tp().write();
}
