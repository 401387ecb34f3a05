#include "leapfrog.H"
#include "sphCloud.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphIntegrators
{
    defineTypeNameAndDebug(leapfrog, 0);
    addToRunTimeSelectionTable(sphIntegrator, leapfrog, dictionary);
}
}


void Foam::sphIntegrators::leapfrog::step(sphCloud& cloud, const scalar dt) const
{
    cloud.kick(0.5*dt);
    cloud.drift(dt);
    cloud.computeAccelerations();
    cloud.kick(0.5*dt);
}
