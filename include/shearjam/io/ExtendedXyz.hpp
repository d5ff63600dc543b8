#pragma once
// Extended XYZ frames for OVITO: line 1 the particle count, line 2
//   Lattice="Lx 0 0 0 Ly 0 0 0 1" Properties=id:I:1:pos:R:3:<columns> Time=t Strain=g
//   LeesEdwardsShift=<g Ly> pbc="T T F" <extra>
// then one line per particle. Positions are written with z = 0 (3 components) because OVITO
// expects three; a trajectory is frames written one after another.
#include <string>
#include <vector>

#include "shearjam/core/Vec2.hpp"

namespace shearjam::io {

struct XyzColumn {
  enum class Type { Real, Integer };
  std::string name;  // no blanks, ':', '=' or '"'; not "id" or "pos"
  Type type = Type::Real;
  int components = 1;          // e.g. 2 for an in-plane vector (OVITO type R:2)
  std::vector<double> values;  // particle-major: values[i * components + c]; integral for Integer
};

struct XyzFrame {
  double Lx = 0, Ly = 0, strain = 0, time = 0;
  std::vector<Vec2> position;
  std::vector<XyzColumn> columns;
  std::vector<std::string> extraHeader;  // "key=value" tokens appended to line 2
};

// std::invalid_argument for inconsistent frames (column lengths, bad names, non-integral integers).
std::string formatXyz(const XyzFrame& frame);

}  // namespace shearjam::io
