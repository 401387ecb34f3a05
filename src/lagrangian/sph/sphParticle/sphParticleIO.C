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
#include "IOstreams.H"
#include "IOField.H"

// The particle's own fields as one list so read/write stay in step
#define SPH_PARTICLE_FIELDS(F) \
    F(vector, "U", U_) F(vector, "a", a_) F(scalar, "rho", rho_) \
    F(scalar, "p", p_) F(scalar, "h", h_) F(scalar, "mass", mass_)

inline Foam::wordList Foam::sphParticle::fieldNames()
{
    #define FIELD_NAME(Type, name, member) name,
    return wordList({SPH_PARTICLE_FIELDS(FIELD_NAME)});
    #undef FIELD_NAME
}


template<class CloudType>
void Foam::sphParticle::readFields(CloudType& c)
{
    const bool valid = c.size();
    particle::readFields(c);
    const word cloudName(c.name());

    #define READ_FIELD(Type, name, member)                                     \
    {                                                                         \
        IOField<Type> f(c.fieldIOobject(name, IOobject::MUST_READ), valid);   \
        checkSize(f, c.size(), cloudName);                                    \
        label i = 0;                                                          \
        for (sphParticle& p : c) p.member = f[i++];                           \
    }
    SPH_PARTICLE_FIELDS(READ_FIELD)
    #undef READ_FIELD

    // A damaged time is refused with its file named, before any pass
    // divides by a mass or a kernel length
    const fileName dir(c.time().path()/c.time().timeName()/cloud::prefix/cloudName);
    HashSet<labelPair, labelPair::Hash<>> ids(2*c.size());
    label i = 0;
    for (const sphParticle& p : c)
    {
        const char* bad =
            !(p.mass_ > 0 && p.mass_ < GREAT) ? "mass"
          : !(p.h_ > 0 && p.h_ < GREAT) ? "h"
          : nullptr;
        if (bad)
        {
            FatalErrorInFunction
                << dir/bad << ": particle " << i << " has " << bad << ' '
                << (bad[0] == 'm' ? p.mass_ : p.h_) << "; every particle needs"
                << " a positive, finite one. The cloud at this time is damaged:"
                << " start from another written time" << exit(FatalError);
        }
        if (!ids.insert(labelPair(p.origProc(), p.origId())))
        {
            FatalErrorInFunction
                << dir/"origId" << ": particle " << i << " repeats the id "
                << p.origId() << " (processor " << p.origProc() << ") of an"
                << " earlier one. The cloud at this time is damaged: start"
                << " from another written time" << exit(FatalError);
        }
        ++i;
    }
}


template<class Type>
void Foam::sphParticle::checkSize
(
    const IOField<Type>& f,
    const label n,
    const word& cloudName
)
{
    if (f.size() != n)
    {
        FatalErrorInFunction
            << f.objectPath() << " has " << f.size() << " values for the "
            << n << " particles of cloud " << cloudName << " (coordinates)."
            << " The cloud at this time is damaged: start from another"
            << " written time" << exit(FatalError);
    }
}


template<class CloudType>
void Foam::sphParticle::writeFields(const CloudType& c)
{
    particle::writeFields(c);
    const label np = c.size();

    #define WRITE_FIELD(Type, name, member)                                    \
    {                                                                         \
        IOField<Type> f(c.fieldIOobject(name, IOobject::NO_READ), np);        \
        label i = 0;                                                          \
        for (const sphParticle& p : c) f[i++] = p.member;                     \
        f.write(np > 0);                                                      \
    }
    SPH_PARTICLE_FIELDS(WRITE_FIELD)
    #undef WRITE_FIELD
}
