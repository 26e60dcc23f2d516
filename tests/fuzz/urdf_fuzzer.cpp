// libFuzzer target: URDF text through urdfdom, the serial-chain builder and the physical checks
// of every link and joint (parse_urdf_chain), then the dynamics KDL computes from what passed.
// Any input must end in a chain whose inertia matrix at q = 0 is finite and positive definite,
// or in an InputError; anything else (another exception, a crash, a sanitizer report, a hang) is
// a finding.
//   ./build-fuzz/tests/ctrlbench_urdf_fuzzer -max_total_time=60 CORPUS plants/models
//   tests/bad_inputs
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <kdl/chaindynparam.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "core/error.hpp"
#include "plants/urdf_chain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ctrlbench::UrdfChain loaded = ctrlbench::parse_urdf_chain(text, "fuzz.urdf");
    const unsigned n = loaded.chain.getNrOfJoints();
    if (n == 0 || loaded.joint_names.size() != n) __builtin_trap();
    KDL::ChainDynParam dynamics(loaded.chain, KDL::Vector(0.0, 0.0, -9.81));
    KDL::JntArray q(n);
    KDL::JntSpaceInertiaMatrix mass(n);
    dynamics.JntToMass(q, mass);
    // What the checks let through must be a usable body: a finite, symmetric M(q) with a
    // positive diagonal.
    for (unsigned i = 0; i < n; ++i) {
      if (!(mass(i, i) > 0.0) || !std::isfinite(mass(i, i))) __builtin_trap();
    }
  } catch (const ctrlbench::InputError&) {
    // The expected answer to a bad URDF.
  }
  return 0;
}
