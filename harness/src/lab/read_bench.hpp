// The [[bench]] and [[stress]] tables of lab.toml (kept apart from lab.cpp's readers).
#pragma once
#include <toml++/toml.h>

#include "shadelab/lab.hpp"

namespace shadelab {

// Reads root's [[bench]] and [[stress]] into `lab` (whose views, programs, exercises and
// variants are read already). Throws InputError with file, line and key.
// Then links each stress check (compare = "stress") to its [[stress]]: program, defines, resolution.
void read_bench_tables(const toml::table& root, Lab& lab);
void link_stress_checks(Lab& lab);

}  // namespace shadelab
