/*---------------------------------------------------------------------------*\
Class
    Foam::viscosityModels::none

Description
    No viscosity: inactive, so the cloud drops it and never loops for it.

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_none_H
#define viscosityModels_none_H

#include "viscosityModel.H"

namespace Foam
{
namespace viscosityModels
{

class none
:
    public viscosityModel
{
public:

    TypeName("none");

    explicit none(const dictionary& dict) : viscosityModel(dict) {}

    virtual bool active() const { return false; }

    virtual void addCoeffs(viscousCoeffs&) const {}
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
