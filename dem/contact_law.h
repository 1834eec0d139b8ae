#pragma once
// The contact laws: each is one file under dem/contact_laws/ defining a value type with
//   static constexpr const char* kName;               its grains.contact name
//   static Law from_scene(const GrainParams&);        its parameters from the scene
//   static double minimum_restitution();              the least grains.restitution it can give
//   double collision_time() const;                    of two mean grains: dt = dt_fraction times it
//   static double first_step_weight(overlap, v_n, dt);  dashpot weight on a contact's first step
//   static double mass_term(m_eff);                   what force() reads of a pair's masses
//   ContactForce force(overlap, v_n, v_t, mass_term, R_eff, dt, double& history, weight) const;
//   double elastic_energy(overlap, R_eff) const;
// (force: pure but for the tangential history; see dem/contact_force.h for the conventions).
// mass_term is derived once for every listed pair at each list build (the engine's
// derive_pair_mass_terms), so that what a law computes from the masses alone (the linear law's
// sqrt(m_eff)) is not computed per contact and step.
// The force loop (force_loop.h) is a template on the law; the engine holds one law of this
// variant and picks the loop once per force pass. To add a law: its file, and its type in
// ContactLaw below.
#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

#include "core/error.h"
#include "core/scene.h"
#include "core/state_archive.h"
#include "dem/contact_laws/hertz.h"
#include "dem/contact_laws/linear.h"

namespace nlgran::dem {

using ContactLaw = std::variant<LinearLaw, HertzLaw>;

namespace detail {
template <std::size_t I = 0>
ContactLaw law_named(const GrainParams& g) {
  if constexpr (I == std::variant_size_v<ContactLaw>) {
    throw InputError("grains.contact = \"" + g.contact + "\" is not a contact law");
  } else {
    using Law = std::variant_alternative_t<I, ContactLaw>;
    if (g.contact == Law::kName) return Law::from_scene(g);
    return law_named<I + 1>(g);
  }
}
template <std::size_t I = 0>
double minimum_restitution_named(const std::string& name) {
  if constexpr (I == std::variant_size_v<ContactLaw>) {
    throw InputError("grains.contact = \"" + name + "\" is not a contact law");
  } else {
    using Law = std::variant_alternative_t<I, ContactLaw>;
    if (name == Law::kName) return Law::minimum_restitution();
    return minimum_restitution_named<I + 1>(name);
  }
}
}  // namespace detail

/// The law grains.contact names, with its parameters from the scene.
inline ContactLaw contact_law(const GrainParams& g) { return detail::law_named(g); }
/// The least restitution the law `name` can give.
inline double minimum_restitution(const std::string& name) { return detail::minimum_restitution_named(name); }
/// The collision time of two mean grains under `law` (dt = dt_fraction times this).
inline double collision_time(const ContactLaw& law) {
  return std::visit([](const auto& l) { return l.collision_time(); }, law);
}
/// The time step of a scene.
inline double time_step(const Scene& s) { return s.run.dt_fraction * collision_time(contact_law(s.grains)); }

/// A law in an archive: its index in ContactLaw, then its parameters.
template <std::size_t I = 0>
void emplace_index(ContactLaw& law, std::size_t index) {
  if constexpr (I < std::variant_size_v<ContactLaw>) {
    if (index == I) law.template emplace<I>();
    else emplace_index<I + 1>(law, index);
  }
}

template <class A>
void archive_law(A& a, ContactLaw& law) {
  std::uint32_t index = std::uint32_t(law.index());
  a.io(index);
  if constexpr (std::is_same_v<A, StateReader>) {
    require_state(index < std::variant_size_v<ContactLaw>, "its contact law is unknown");
    emplace_index(law, index);
  }
  std::visit([&](auto& l) { a.io(l); }, law);
}

}  // namespace nlgran::dem
