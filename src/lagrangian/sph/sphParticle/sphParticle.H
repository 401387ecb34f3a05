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
    Foam::sphParticle

Description
    An SPH fluid particle: an OpenFOAM particle (so it lives in the mesh and
    is read, written and converted by foamToVTK like any cloud) carrying
    velocity U, acceleration a, density rho, pressure p, smoothing length h
    and mass. Its id is the particle's origId. The SPH loops do not run on
    these objects but on the cloud's contiguous arrays (sphFluidState).

SourceFiles
    sphParticle.C
    sphParticleIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticle_H
#define sphParticle_H

#include "particle.H"
#include "IOField.H"
#include "HashSet.H"
#include "labelPair.H"
#include "IOstream.H"
#include "autoPtr.H"

namespace Foam
{

class sphParticle;

Ostream& operator<<(Ostream&, const sphParticle&);

class sphParticle
:
    public particle
{
    vector U_;
    vector a_;
    scalar rho_;
    scalar p_;
    scalar h_;
    scalar mass_;

public:

    //- Size in bytes of the fields (binary transfer)
    static const std::size_t sizeofFields;

    //- Construct from the mesh topology found for it (no tracking)
    sphParticle
    (
        const polyMesh& mesh,
        const barycentric& coordinates,
        const label celli,
        const label tetFacei,
        const label tetPti
    )
    :
        particle(mesh, coordinates, celli, tetFacei, tetPti),
        U_(Zero), a_(Zero), rho_(0), p_(0), h_(0), mass_(0)
    {}

    //- Construct at a position (the cell is searched for)
    sphParticle
    (
        const polyMesh& mesh,
        const vector& position,
        const label celli = -1
    )
    :
        particle(mesh, position, celli),
        U_(Zero), a_(Zero), rho_(0), p_(0), h_(0), mass_(0)
    {}

    sphParticle
    (
        const polyMesh& mesh,
        Istream& is,
        bool readFields = true,
        bool newFormat = true
    );

    sphParticle(const sphParticle& p) = default;

    virtual autoPtr<particle> clone() const
    {
        return autoPtr<particle>(new sphParticle(*this));
    }

    class iNew
    {
        const polyMesh& mesh_;

    public:

        iNew(const polyMesh& mesh) : mesh_(mesh) {}

        autoPtr<sphParticle> operator()(Istream& is) const
        {
            return autoPtr<sphParticle>::New(mesh_, is, true);
        }
    };


    // Access

        vector& U() { return U_; }
        vector& a() { return a_; }
        scalar& rho() { return rho_; }
        scalar& p() { return p_; }
        scalar& h() { return h_; }
        scalar& mass() { return mass_; }
        const vector& U() const { return U_; }
        const vector& a() const { return a_; }
        scalar rho() const { return rho_; }
        scalar p() const { return p_; }
        scalar h() const { return h_; }
        scalar mass() const { return mass_; }

        //- f(U, a, rho, p, h, mass, origId): the fields besides the
        //  position, in the order of sphFluidState::withParticleFields
        template<class F>
        void withFields(const F& f) { f(U_, a_, rho_, p_, h_, mass_, origId()); }
        template<class F>
        void withFields(const F& f) const { f(U_, a_, rho_, p_, h_, mass_, origId()); }


    // I-O

        template<class CloudType>
        static void readFields(CloudType& c);

        template<class CloudType>
        static void writeFields(const CloudType& c);

        //- The files of this particle's own fields (beside particle's
        //  coordinates, positions, origId and origProcId)
        //- A field with as many values as the cloud has particles, or a
        //  FatalError naming its file
        template<class Type>
        static void checkSize(const IOField<Type>& f, const label n, const word& cloudName);

        static inline wordList fieldNames();

        friend Ostream& operator<<(Ostream&, const sphParticle&);
};

} // End namespace Foam

#ifdef NoRepository
    #include "sphParticleIO.C"
#endif

#endif
