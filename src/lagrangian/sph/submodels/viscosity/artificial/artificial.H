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
    Foam::viscosityModels::artificial

Description
    Monaghan's artificial viscosity (Monaghan 1992), approaching pairs
    only: `{ type artificial; alpha 0.1; beta 0; }`. Its pair term is
    artificialTerm.H. In 2D its shear viscosity is about alpha c0 h/8:
    keep alpha as small as stability allows.

SourceFiles
    artificial.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_artificial_H
#define viscosityModels_artificial_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class artificial
:
    public viscosityModel
{
    const scalar alpha_;
    const scalar beta_;

public:

    TypeName("artificial");

    explicit artificial(const dictionary& dict);

    virtual void addTerm(viscousTerms& terms) const;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
