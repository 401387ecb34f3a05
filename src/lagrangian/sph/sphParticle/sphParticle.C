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

#include "sphParticle.H"

const std::size_t Foam::sphParticle::sizeofFields
(
    sizeof(sphParticle) - sizeof(particle)
);


Foam::sphParticle::sphParticle
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat)
{
    // A cell or face past the mesh would be followed into memory that is
    // not the mesh's
    if
    (
        cell() < 0 || cell() >= mesh.nCells()
     || tetFace() < 0 || tetFace() >= mesh.nFaces()
    )
    {
        FatalIOErrorInFunction(is)
            << "a particle in cell " << cell() << ", face " << tetFace()
            << ": the mesh has " << mesh.nCells() << " cells and "
            << mesh.nFaces() << " faces. The cloud's coordinates at this time"
            << " are damaged: start from another written time"
            << exit(FatalIOError);
    }
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is >> U_ >> a_ >> rho_ >> p_ >> h_ >> mass_;
        }
        else
        {
            is.read(reinterpret_cast<char*>(&U_), sizeofFields);
        }
    }
    is.check(FUNCTION_NAME);
}


Foam::Ostream& Foam::operator<<(Ostream& os, const sphParticle& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.U_ << token::SPACE << p.a_
            << token::SPACE << p.rho_ << token::SPACE << p.p_
            << token::SPACE << p.h_ << token::SPACE << p.mass_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write(reinterpret_cast<const char*>(&p.U_), sphParticle::sizeofFields);
    }
    os.check(FUNCTION_NAME);
    return os;
}
