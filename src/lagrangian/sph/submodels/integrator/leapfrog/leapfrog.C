#include "leapfrog.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphIntegrators
{
    defineTypeNameAndDebug(leapfrog, 0);
    addToRunTimeSelectionTable(sphIntegrator, leapfrog, dictionary);
}
}


void Foam::sphIntegrators::leapfrog::step(sphStepper& stepper, const scalar dt) const
{
    stepper.kick(0.5*dt);
    stepper.drift(dt);
    stepper.accelerations();
    stepper.kick(0.5*dt);
}
