#pragma once
// Sums over one body's particles, for the contact tests: which velocity field a body moves on
// (a body in a contact gets its own, named after it) and the mass-weighted mean of a component
// of its particles' velocity or position.
#include <algorithm>
#include <string>

#include <yaml-cpp/yaml.h>

#include "support.hpp"
#include "tsuchi/solver.hpp"

namespace tsuchi::test {

template <int Dim>
int field_of(const Particles<Dim>& P, const std::string& body) {
  const auto& names = P.velocity_field_names;
  const auto it = std::find(names.begin(), names.end(), body);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Mass-weighted mean over field f's particles of sum_d direction[d] x (velocity, or position
// where velocity is false) component d.
template <int Dim>
double field_mean(const Particles<Dim>& P, int f, const double (&direction)[Dim], bool velocity) {
  double m = 0.0, s = 0.0;
  for (Index p = 0; p < P.count; ++p) {
    if (P.velocity_field[p] != f) continue;
    double along = 0.0;
    for (int d = 0; d < Dim; ++d)
      along += direction[d] * (velocity ? P.velocity[p * Dim + d] : P.position[p * Dim + d]);
    m += P.mass[p];
    s += P.mass[p] * along;
  }
  return s / m;
}

// The model's condition named `name` (a contact, a rigid body, a plugin's), or null.
template <int Dim>
const Condition<Dim>* condition_named(const Solver<Dim>& solver, const std::string& name) {
  for (const auto& c : solver.conditions)
    if (c.name == name) return c.condition.get();
  return nullptr;
}

// A `contact` entry: bodies a and b, friction mu.
inline YAML::Node contact_entry(const std::string& a, const std::string& b, double mu) {
  YAML::Node contact;
  contact["bodies"].push_back(a);
  contact["bodies"].push_back(b);
  contact["friction"] = mu;
  return contact;
}

// The colliding disks of share/scenarios/verification/colliding_disks.yaml, off-centre (the
// upper disk moves along x only, so that the lower one slides past it), in Coulomb contact
// with mu = 0.3, for 2 s, no output.
inline YAML::Node disks_in_contact() {
  YAML::Node s = read_yaml("share/scenarios/verification/colliding_disks.yaml");
  s["bodies"][1]["velocity"][1] = 0.0;
  s["contact"].push_back(contact_entry("lower_left", "upper_right", 0.3));
  s["time"]["duration"] = 2.0;
  s.remove("output");
  return s;
}

// The least-squares slope of y(t) from sums of t, y, t^2 and t y, accumulated point by point.
struct LineFit {
  double n = 0, t = 0, y = 0, tt = 0, ty = 0;
  void add(double ti, double yi) {
    n += 1;
    t += ti;
    y += yi;
    tt += ti * ti;
    ty += ti * yi;
  }
  double slope() const { return (n * ty - t * y) / (n * tt - t * t); }
};

}  // namespace tsuchi::test
