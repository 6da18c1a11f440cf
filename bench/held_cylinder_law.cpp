#include "bench/held_cylinder_law.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

double HeldCylinderSpec::capArea_m2() const { return M_PI / 4 * bore_m * bore_m; }

double HeldCylinderSpec::rodArea_m2() const { return M_PI / 4 * (bore_m * bore_m - rod_m * rod_m); }

namespace {

/// The chambers' volumes at the reference extension.
void referenceVolumes(const HeldCylinderSpec& s, double x0, double& capV0, double& rodV0) {
    capV0 = s.dead_volume_m3 + s.capArea_m2() * x0;
    rodV0 = s.dead_volume_m3 + s.rodArea_m2() * (s.stroke_m - x0);
}

}  // namespace

HeldCylinderState calcHeldCylinder(const HeldCylinderSpec& s, double x0, double push0, double x) {
    double capV0 = 0, rodV0 = 0;
    referenceVolumes(s, x0, capV0, rodV0);
    const double Acap = s.capArea_m2(), Arod = s.rodArea_m2();
    // The valve closed on push0: the other chamber at the precharge, the loaded one (the cap
    // side for a push, the rod side for a pull) at what makes the net push push0.
    const double capP0 = push0 >= 0 ? (push0 + Arod * s.precharge_Pa) / Acap : s.precharge_Pa;
    const double rodP0 = push0 >= 0 ? s.precharge_Pa : (Acap * s.precharge_Pa - push0) / Arod;
    // A chamber squeezed to nothing would need infinite pressure: the log law keeps the
    // volumes positive for any physical stroke; the floor only guards the logarithm.
    const double capV = std::max(capV0 + Acap * (x - x0), 1e-3 * capV0);
    const double rodV = std::max(rodV0 - Arod * (x - x0), 1e-3 * rodV0);
    HeldCylinderState c;
    c.capPressure_Pa = capP0 - s.bulk_modulus_Pa * std::log(capV / capV0);
    c.rodPressure_Pa = rodP0 - s.bulk_modulus_Pa * std::log(rodV / rodV0);
    c.push_N = Acap * std::max(0.0, c.capPressure_Pa) - Arod * std::max(0.0, c.rodPressure_Pa);
    return c;
}

double calcHeldCylinderStiffness(const HeldCylinderSpec& s, double x0) {
    double capV0 = 0, rodV0 = 0;
    referenceVolumes(s, x0, capV0, rodV0);
    const double Acap = s.capArea_m2(), Arod = s.rodArea_m2();
    return s.bulk_modulus_Pa * (Acap * Acap / capV0 + Arod * Arod / rodV0);
}

}  // namespace forkbench
