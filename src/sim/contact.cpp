#include "sim/contact.hpp"

#include <initializer_list>
#include <utility>

namespace gaitswarm::sim::detail {
namespace {

constexpr int kSlip = dContactSlip1 | dContactSlip2;

float mix(float mine, float other, int n) {
  switch (n) {
    case 1: return mine;
    case 2: return other;
    case 3: return (mine + other) / 2.0f;
    default: return 0.0f;
  }
}

int presence(const SurfaceParams& a, const SurfaceParams& b, int bit) {
  return ((a.mode & bit) ? 1 : 0) + ((b.mode & bit) ? 2 : 0);
}

}  // namespace

const SurfaceParams& nao_surface() {
  static const SurfaceParams s{dContactSoftERP | dContactSoftCFM | kSlip, dInfinity, 0.6f, 1e-4f, 0.001f, 10.0f,
                               5e-3f, 5e-3f};
  return s;
}

const SurfaceParams& ground_surface() {
  static const SurfaceParams s{dContactSoftERP | kSlip, dInfinity, 0.2f, 0.01f, 0.8f, 2.0f, 5e-3f, 5e-3f};
  return s;
}

const SurfaceParams& ball_surface() {
  static const SurfaceParams s{dContactBounce | dContactSoftERP | dContactSoftCFM | kSlip, dInfinity, 0.5f, 0.05f,
                               0.8f, 0.8f, 0.6f, 0.6f};
  return s;
}

dSurfaceParameters combine_surfaces(const SurfaceParams& mine, const SurfaceParams& other) {
  dSurfaceParameters s{};
  s.mode = 0;
  s.mu = mine.mu * 0.5f + other.mu * 0.5f;
  // An optional property (its mode bit): mixed from the surfaces that have it, else left unset.
  using Field = std::pair<float SurfaceParams::*, dReal dSurfaceParameters::*>;
  auto blend = [&](int bit, std::initializer_list<Field> fields) {
    const int n = presence(mine, other, bit);
    if (n == 0) return;
    for (const auto& [from, to] : fields) s.*to = mix(mine.*from, other.*from, n);
    s.mode |= bit;
  };
  blend(dContactSoftCFM, {{&SurfaceParams::soft_cfm, &dSurfaceParameters::soft_cfm}});
  blend(dContactSoftERP, {{&SurfaceParams::soft_erp, &dSurfaceParameters::soft_erp}});
  blend(dContactBounce, {{&SurfaceParams::bounce, &dSurfaceParameters::bounce},
                         {&SurfaceParams::bounce_vel, &dSurfaceParameters::bounce_vel}});
  blend(dContactSlip1, {{&SurfaceParams::slip1, &dSurfaceParameters::slip1}});
  blend(dContactSlip2, {{&SurfaceParams::slip2, &dSurfaceParameters::slip2}});
  return s;
}

}  // namespace gaitswarm::sim::detail
