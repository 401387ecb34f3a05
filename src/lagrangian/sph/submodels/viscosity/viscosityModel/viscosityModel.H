/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::viscosityModel

Description
    Base class of the SPH viscous accelerations. A cloud may combine several
    (a physical one and an artificial stabiliser), given like fvOptions:

        viscosity { type laminar; nu 1e-6; }             // one model
        viscosity
        {
            water      { type laminar;    nu    1e-6; }
            stabiliser { type artificial; alpha 0.02; }
        }

    `type none` (or an empty dictionary) adds nothing and costs nothing:
    the cloud never loops for it.

SourceFiles
    viscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModel_H
#define viscosityModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "PtrList.H"
#include "runTimeSelectionTables.H"
#include "viscousTerms.H"

namespace Foam
{

class viscosityModel
{
public:

    TypeName("viscosityModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        viscosityModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit viscosityModel(const dictionary&) {}

    static autoPtr<viscosityModel> New(const dictionary& dict);

    //- All models of a `viscosity` entry, without the `none` ones
    static PtrList<viscosityModel> NewList(const dictionary& viscosityDict);

    virtual ~viscosityModel() = default;

    //- False for `none`
    virtual bool active() const { return true; }

    //- Add this model's coefficients to its own pair term (in its folder;
    //  viscousTerms.H lists them), which the pair-force pass evaluates
    virtual void addTerm(viscousTerms& terms) const = 0;
};

} // End namespace Foam

#endif
