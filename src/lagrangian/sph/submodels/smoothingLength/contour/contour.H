/*---------------------------------------------------------------------------*\
Class
    Foam::smoothingLengthModels::contour

Description
    The contour weight alone: contourDensity with w_d = 1, so only the
    control particles at the skeleton's nodes and the particles within
    their kernels change h (the kernel fits the node's level contour;
    seed eq. 4.2). Same dictionary as contourDensity without epsilon/mean.

SourceFiles
    contour.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingLengthModels_contour_H
#define smoothingLengthModels_contour_H

#include "contourDensity.H"

namespace Foam
{
namespace smoothingLengthModels
{

class contour
:
    public contourDensity
{
public:

    TypeName("contour");

    explicit contour(const dictionary& dict)
    :
        contourDensity(dict, false)
    {}
};

} // End namespace smoothingLengthModels
} // End namespace Foam

#endif
