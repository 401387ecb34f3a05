/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Function
    Foam::selectModel

Description
    The one run-time selector all submodel families share: reads `type`
    from the model's dictionary and constructs it from the family's RTS
    table; an unknown name is a FatalIOError naming the dictionary, the
    keyword and every valid choice.

\*---------------------------------------------------------------------------*/

#ifndef selectModel_H
#define selectModel_H

#include "dictionary.H"
#include "keywords.H"
#include "autoPtr.H"
#include "error.H"

namespace Foam
{

//- The model modelType of Base's table (a family whose type has a default
//  read it itself); unknown: FatalIOError naming keyword and the choices
template<class Base, class... Args>
autoPtr<Base> selectModelType
(
    const dictionary& dict,
    const word& family,
    const word& modelType,
    Args&&... args
)
{
    auto cstrIter = Base::dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            family,
            modelType,
            *Base::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<Base>(cstrIter()(dict, std::forward<Args>(args)...));
}


//- The model named by dict's `type`
template<class Base, class... Args>
autoPtr<Base> selectModel
(
    const dictionary& dict,
    const word& family,
    Args&&... args
)
{
    return selectModelType<Base>
    (
        dict, family, keywords::get<word>(dict, "type"),
        std::forward<Args>(args)...
    );
}

} // End namespace Foam

#endif
