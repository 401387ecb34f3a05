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
    Foam::controlModels::none

Description
    No control (the default when the cloud's dictionary has no `control`):
    the cloud makes no control call, so a run is bit for bit the plain one.

SourceFiles
    noControl.C

\*---------------------------------------------------------------------------*/

#ifndef controlModels_none_H
#define controlModels_none_H

#include "controlModel.H"

namespace Foam
{
namespace controlModels
{

class none
:
    public controlModel
{
public:

    TypeName("none");

    none(const dictionary& dict, const fileName& surfaceDir)
    :
        controlModel(dict, surfaceDir)
    {
        // `type none` switches control off and keeps the settings for
        // when it is switched on again
        keywords::markWhole(dict);
    }

    virtual bool active() const { return false; }

    virtual void initialise(const sphFluidState&, const scalar, const pointField&)
    {}

    virtual void move(const scalar) {}
};

} // End namespace controlModels
} // End namespace Foam

#endif
