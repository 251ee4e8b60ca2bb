#pragma once
// A Manchester-benchmark-like passenger car per rail, shared by the tests that need a 10-DOF
// half vehicle (the numbers only need to be plausible; cases/vehicles/manchester.ini has the
// benchmark's own).
#include "vehicle/vehicle.hpp"

namespace trackdyn::test {

inline vehicle::HalfCar sample_car() {
    vehicle::HalfCar h;
    h.m_body = 16000;
    h.I_body = 5.5e5;
    h.m_bogie = 1300;
    h.I_bogie = 900;
    h.m_wheel = 900;
    h.k1 = 0.6e6;
    h.c1 = 2e3;
    h.k2 = 0.2e6;
    h.c2 = 1e3;
    h.bogie_distance = 19;
    h.wheelbase = 2.56;
    return h;
}

} // namespace trackdyn::test
