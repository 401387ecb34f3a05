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
    Foam::kinematicViscosity

Description
    Base of the physical viscosity models: a kinematic viscosity `nu`
    (>= 0), added to the model's own pair term. laminar and monaghan2005
    differ only in that term.

\*---------------------------------------------------------------------------*/

#ifndef kinematicViscosity_H
#define kinematicViscosity_H

#include "viscosityModel.H"
#include "keywords.H"

namespace Foam
{

class kinematicViscosity
:
    public viscosityModel
{
    const scalar nu_;

protected:

    //- nu added to the Term of terms
    template<class Term>
    void addNu(viscousTerms& terms) const { terms.get<Term>().nu += nu_; }

public:

    explicit kinematicViscosity(const dictionary& dict)
    :
        viscosityModel(dict),
        nu_(keywords::get<scalar>(dict, "nu"))
    {
        if (nu_ < 0)
        {
            FatalIOErrorInFunction(dict)
                << "nu must be >= 0, not " << nu_ << exit(FatalIOError);
        }
    }
};

} // End namespace Foam

#endif
