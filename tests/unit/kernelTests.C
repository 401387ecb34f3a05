/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    Kernel tests: every kernel type in 2D and 3D against analytic properties
    (normalisation by independent quadrature, compact support, positivity,
    odd gradient, finite-difference derivatives and Laplacians), the Mueller
    et al. 2003 viscosity Laplacian, the mueller2003 composite, and the
    tabulated copy (sphKernelTable).
\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "sphKernel.H"
#include "sphKernelTable.H"
#include "mathematicalConstants.H"

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace Foam;

namespace
{

const double pi = constant::mathematical::pi;

autoPtr<sphKernel> makeKernel(const word& type, const label nDim)
{
    dictionary d;
    d.add("type", type);
    return sphKernel::New(d, nDim);
}

// n-point Gauss-Legendre rule on [-1, 1] (Newton iteration on P_n)
void gaussLegendre(const int n, std::vector<double>& x, std::vector<double>& w)
{
    x.resize(n);
    w.resize(n);
    for (int i = 0; i < n; ++i)
    {
        double z = std::cos(pi*(i + 0.75)/(n + 0.5)), dp = 1;
        for (int it = 0; it < 100; ++it)
        {
            double p0 = 1, p1 = z;
            for (int k = 2; k <= n; ++k)
            {
                const double p2 = ((2*k - 1)*z*p1 - (k - 1)*p0)/k;
                p0 = p1;
                p1 = p2;
            }
            dp = n*(z*p1 - p0)/(z*z - 1);
            const double dz = p1/dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        x[i] = z;
        w[i] = 2/((1 - z*z)*dp*dp);
    }
}

// Integral of W over the d-ball of radius 2h: composite 8-point
// Gauss-Legendre on 200 radial panels (panel edges at q = 0.01 k, so the
// cubic-spline join q = 1 is a panel edge)
double integrateW(const sphKernel& k, const double h)
{
    std::vector<double> x, w;
    gaussLegendre(8, x, w);
    const int nPanels = 200;
    const double a = 2*h/nPanels;
    double sum = 0;
    for (int p = 0; p < nPanels; ++p)
    {
        for (size_t g = 0; g < x.size(); ++g)
        {
            const double r = a*(p + 0.5*(1 + x[g]));
            const double shell =
                k.nDim() == 2 ? 2*pi*r : 4*pi*r*r;
            sum += 0.5*a*w[g]*shell*k.W(r, h);
        }
    }
    return sum;
}

// Laplacian of W(|x|) by fourth-order central second differences along the
// Cartesian axes (second order is too coarse near the viscosity kernel's
// 1/r singularity)
double fdLaplacian(const sphKernel& k, const vector& x, const double h)
{
    const double d = 1e-3*h;
    auto W = [&](const vector& y){ return k.W(mag(y), h); };
    double lap = 0;
    for (label i = 0; i < k.nDim(); ++i)
    {
        vector e(Zero);
        e[i] = d;
        lap +=
            (-W(x + 2*e) + 16*W(x + e) - 30*W(x) + 16*W(x - e) - W(x - 2*e))
           /(12*d*d);
    }
    return lap;
}


vector randomDirection(std::mt19937& gen, const label nDim)
{
    std::normal_distribution<double> n(0, 1);
    vector v(n(gen), n(gen), nDim == 3 ? n(gen) : 0);
    return v/mag(v);
}

struct KernelCase
{
    const char* type;
    label nDim;
};

void PrintTo(const KernelCase& c, std::ostream* os)
{
    *os << c.type << ' ' << c.nDim << 'D';
}

std::string caseName(const testing::TestParamInfo<KernelCase>& i)
{
    return std::string(i.param.type) + std::to_string(i.param.nDim) + "D";
}

class KernelTest : public testing::TestWithParam<KernelCase>
{
protected:
    const word type_ = GetParam().type;
    const label nDim_ = GetParam().nDim;
    autoPtr<sphKernel> k_ = makeKernel(type_, nDim_);

    //- mueller2003 mixes three kernels: its dWdr and lapW are not the
    //  derivatives of its W by design
    bool composite() const { return type_ == "mueller2003"; }
};

} // End anonymous namespace


TEST_P(KernelTest, NormalisedToOne)
{
    for (const double h : {1.0, 0.37, 2.5})
    {
        EXPECT_NEAR(integrateW(*k_, h), 1.0, 1e-6) << "h = " << h;
    }
}


TEST_P(KernelTest, CompactSupportAndPositive)
{
    const double h = 0.37;
    for (const double q : {2.0, 2.0 + 1e-12, 2.1, 3.0, 100.0})
    {
        EXPECT_EQ(k_->W(q*h, h), 0) << "q = " << q;
        EXPECT_EQ(k_->dWdr(q*h, h), 0) << "q = " << q;
        EXPECT_EQ(k_->lapW(q*h, h), 0) << "q = " << q;
        EXPECT_EQ(k_->gradW(vector(q*h, 0, 0), h), vector::zero);
    }
    for (int i = 1; i < 2000; ++i)
    {
        const double q = 2.0*i/2000;
        EXPECT_GE(k_->W(q*h, h), 0) << "q = " << q;
    }
}


TEST_P(KernelTest, GradientIsOdd)
{
    std::mt19937 gen(1);
    std::uniform_real_distribution<double> u(0, 2.2);
    const double h = 0.37;
    for (int i = 0; i < 1000; ++i)
    {
        const vector rij = u(gen)*h*randomDirection(gen, nDim_);
        const vector g = k_->gradW(rij, h), gm = k_->gradW(-rij, h);
        for (direction d = 0; d < 3; ++d)
        {
            EXPECT_EQ(gm[d], -g[d]);
        }
        // ... and it is dW/dr along rij/|rij|
        const vector expect = k_->dWdr(mag(rij), h)*rij/mag(rij);
        EXPECT_NEAR(mag(g - expect), 0, 1e-12*(mag(expect) + 1e-300));
    }
}


TEST_P(KernelTest, DerivativeMatchesFiniteDifference)
{
    if (composite()) GTEST_SKIP() << "dWdr is spiky's by design";
    const double h = 0.37, dr = 1e-5*h;
    for (int i = 0; i <= 190; ++i)
    {
        const double q = 0.05 + 0.01*i;
        if (std::abs(q - 1) < 1e-3) continue;   // cubicSpline join
        const double r = q*h;
        const double fd = (k_->W(r + dr, h) - k_->W(r - dr, h))/(2*dr);
        const double exact = k_->dWdr(r, h);
        EXPECT_NEAR(exact, fd, 1e-5*std::abs(exact)) << "q = " << q;
    }
}


TEST_P(KernelTest, LaplacianMatchesFiniteDifference)
{
    if (composite()) GTEST_SKIP() << "lapW is viscosityKernel's by design";
    std::mt19937 gen(2);
    const double h = 0.37;
    std::vector<double> q, fd, exact;
    double peak = 0;
    for (int i = 0; i <= 160; ++i)
    {
        const double qi = 0.3 + 0.01*i;
        if (std::abs(qi - 1) < 0.01) continue;  // cubicSpline: f''' jumps
        const vector x = qi*h*randomDirection(gen, nDim_);
        q.push_back(qi);
        fd.push_back(fdLaplacian(*k_, x, h));
        exact.push_back(k_->lapW(qi*h, h));
        peak = std::max(peak, std::abs(exact.back()));
    }
    for (size_t i = 0; i < q.size(); ++i)
    {
        EXPECT_NEAR(exact[i], fd[i], 1e-5*peak) << "q = " << q[i];
    }
}


// Mueller et al. 2003, eq. 22 with support R = 2h: lap W = 45/(pi R^6) (R - r)
static double muellerLap3D(const double r, const double h)
{
    const double R = 2*h;
    return r < R ? 45/(pi*std::pow(R, 6))*(R - r) : 0;
}

TEST(ViscosityKernel, Laplacian3DIsMueller2003)
{
    const auto k = makeKernel("viscosityKernel", 3);
    for (const double h : {1.0, 0.37})
    {
        const double peak = muellerLap3D(0, h);
        for (int i = 0; i < 200; ++i)
        {
            const double q = i == 0 ? 1e-3 : 0.01*i;
            EXPECT_NEAR(k->lapW(q*h, h), muellerLap3D(q*h, h), 1e-6*peak)
                << "h = " << h << ", q = " << q;
        }
    }
}

// LIBRARY BUG (reported, test kept as is): viscosityKernel::lapW is
// f'' + 2 f'/q, whose two terms are each ~ +-0.25/s^3 and cancel: the
// relative error is 5e-5 at q = 1e-4, 17 % at 1e-5, and at q = 1e-6 the
// result is +-170 times the true value (sign flipping). sphKernelTable
// samples lapW at q = 1e-3*dq = 9.765625e-7 for its first entry, so the
// tabulated lapW of viscosityKernel and mueller2003 (3D) is wrong for
// r < h/1024. (Closed form in 3D: f'' + 2 f'/q = 1.5 (1 - q/2).)
TEST(ViscosityKernel, Laplacian3DNearOrigin)
{
    const auto k = makeKernel("viscosityKernel", 3);
    for (const double h : {1.0, 0.37})
    {
        const double peak = muellerLap3D(0, h);
        for (const double q : {1e-6, 9.765625e-7, 1e-5, 1e-4})
        {
            EXPECT_NEAR(k->lapW(q*h, h), muellerLap3D(q*h, h), 1e-6*peak)
                << "h = " << h << ", q = " << q;
        }
    }
}


TEST(Mueller2003, IsPoly6SpikyViscosity)
{
    for (const label nDim : {2, 3})
    {
        const auto m = makeKernel("mueller2003", nDim);
        const auto p6 = makeKernel("poly6", nDim);
        const auto sp = makeKernel("spiky", nDim);
        const auto vk = makeKernel("viscosityKernel", nDim);
        const double h = 0.37;
        for (int i = 0; i <= 220; ++i)
        {
            const double r = 0.01*i*h + 1e-3*h;
            EXPECT_DOUBLE_EQ(m->W(r, h), p6->W(r, h)) << nDim << "D r/h " << r/h;
            EXPECT_DOUBLE_EQ(m->dWdr(r, h), sp->dWdr(r, h)) << nDim << "D r/h " << r/h;
            EXPECT_DOUBLE_EQ(m->lapW(r, h), vk->lapW(r, h)) << nDim << "D r/h " << r/h;
        }
    }
}


// The tabulated copy against the exact kernel. W is compared to 1e-6 of
// W(0,h); dW/dr and lap W to 5e-6 of their peak: linear interpolation on
// 2048 intervals is only good to dq^2/8 max|f'''| = 1.8e-6 of the peak for
// wendlandC2's dW/dr.
// lap W is tested where it is bounded (not spiky's, not the 2D viscosity
// kernel's). The viscosity kernel's own W is singular at r = 0, so
// "relative to W(0,h)" has no meaning for it: only its 3D lapW (Mueller's
// linear form) is tested.
static void checkTable
(
    const word& type, const label nDim, const std::vector<double>& qs
)
{
    const auto k = makeKernel(type, nDim);
    const sphKernelTable table(*k);
    const bool viscousLap = type == "viscosityKernel" || type == "mueller2003";
    const bool hasW = type != "viscosityKernel";
    const bool hasLap =
        type == "cubicSpline" || type == "wendlandC2" || type == "poly6"
     || (nDim == 3 && viscousLap);

    // Peaks at h = 1 from the exact kernel
    double peakW = k->W(0, 1), peakD = 0, peakL = 0;
    for (int i = 1; i <= 20000; ++i)
    {
        const double q = 2.0*i/20000;
        peakD = std::max(peakD, std::abs(k->dWdr(q, 1)));
        if (q > 0.01) peakL = std::max(peakL, std::abs(k->lapW(q, 1)));
    }

    // Worst |table - exact|/tolerance per quantity, and where
    struct Worst { double ratio = 0, q = 0, h = 0, table = 0, exact = 0; };
    Worst wW, wD, wL;
    auto check = [](Worst& w, double t, double e, double tol, double q, double h)
    {
        if (std::abs(t - e)/tol > w.ratio) w = Worst{std::abs(t - e)/tol, q, h, t, e};
    };

    std::mt19937 gen(3);
    std::uniform_real_distribution<double> uh(0.01, 3);
    for (const double q : qs)
    {
        const double h = uh(gen), r = q*h, hd = std::pow(h, nDim);
        if (hasW)
        {
            check(wW, table.W(r, h), k->W(r, h), 1e-6*peakW/hd, q, h);
            check(wD, table.dWdr(r, h), k->dWdr(r, h), 5e-6*peakD/(hd*h), q, h);
        }
        if (hasLap)
        {
            const double exact = viscousLap ? muellerLap3D(r, h) : k->lapW(r, h);
            check(wL, table.lapW(r, h), exact, 5e-6*peakL/(hd*h*h), q, h);
        }
    }
    const std::pair<const char*, Worst> worst[] =
        {{"W", wW}, {"dWdr", wD}, {"lapW", wL}};
    for (const auto& w : worst)
    {
        EXPECT_LE(w.second.ratio, 1)
            << w.first << ": worst error " << w.second.ratio << " x tolerance"
            << " at q = " << w.second.q << ", h = " << w.second.h
            << ": table " << w.second.table << ", exact " << w.second.exact;
    }
}

// Random r in [dq h, 2.1h), h in [0.01, 3]; the first table interval
// [0, dq h) is tested on its own below
TEST_P(KernelTest, TableMatchesExactKernel)
{
    std::mt19937 gen(4);
    std::uniform_real_distribution<double> uq(sphKernel::kappa/2048, 2.1);
    std::vector<double> qs(20000);
    for (double& q : qs) q = uq(gen);
    checkTable(type_, nDim_, qs);
}

// r = 0 (the self term of the density sum) and inside the first interval.
// LIBRARY BUG (reported, test kept as is): the table's entry 0 is sampled at
// q = 1e-3*dq instead of 0 (for the singular viscosity kernel). That shifts
// spiky's W(0) -- the self term of the density -- by -1.46e-6 relative
// (fails), gives the smooth kernels a non-zero dW/dr(0) of 2e-6 to 5e-6 of
// the peak (within tolerance), and with the lapW cancellation above makes
// the 3D lapW of viscosityKernel/mueller2003 wrong on [0, dq h) (fails).
TEST_P(KernelTest, TableAtOrigin)
{
    const double dq = sphKernel::kappa/2048;
    checkTable(type_, nDim_, {0, 0.25*dq, 0.5*dq, 0.75*dq});
}


INSTANTIATE_TEST_SUITE_P
(
    AllKernels,
    KernelTest,
    testing::Values
    (
        KernelCase{"cubicSpline", 2}, KernelCase{"cubicSpline", 3},
        KernelCase{"wendlandC2", 2}, KernelCase{"wendlandC2", 3},
        KernelCase{"poly6", 2}, KernelCase{"poly6", 3},
        KernelCase{"spiky", 2}, KernelCase{"spiky", 3},
        KernelCase{"viscosityKernel", 2}, KernelCase{"viscosityKernel", 3},
        KernelCase{"mueller2003", 2}, KernelCase{"mueller2003", 3}
    ),
    caseName
);
