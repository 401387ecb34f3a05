/*---------------------------------------------------------------------------*\
Class
    Foam::sphIntegrator

Description
    Base class of the time integrators, selected by
    `integrator { type <name>; CFL 0.4; forceFactor 0.25; viscousFactor 0.125; }`.
    It also owns the adaptive time step: the smallest of the acoustic CFL
    limit CFL h/(c0 + |v|max), the force limit forceFactor sqrt(h/|a|max)
    and the viscous limit viscousFactor h^2/nu (Monaghan 1992; Morris 1997).

SourceFiles
    sphIntegrator.C

\*---------------------------------------------------------------------------*/

#ifndef sphIntegrator_H
#define sphIntegrator_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "sphFluidState.H"

namespace Foam
{

class sphCloud;

class sphIntegrator
{
    const scalar CFL_;
    const scalar forceFactor_;
    const scalar viscousFactor_;

public:

    //- The largest CFL at which every smoothing-length model stayed
    //  bounded in the stability study (README): above it, a warning
    static constexpr scalar stableCFL = 1.6;

    TypeName("sphIntegrator");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphIntegrator,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    explicit sphIntegrator(const dictionary& dict);

    static autoPtr<sphIntegrator> New(const dictionary& dict);

    virtual ~sphIntegrator() = default;

    //- Advance the cloud by dt
    virtual void step(sphCloud& cloud, const scalar dt) const = 0;

    //- Largest stable step for the current state
    scalar maxDeltaT
    (
        const sphFluidState& s,
        const scalar c0,
        const scalar nu
    ) const;
};

} // End namespace Foam

#endif
