// A program outside the filosim tree, built only from the installed headers and package.
#include <filosim/common/units.h>
#include <filosim/scene/loader.h>

#include <cstdio>

int main() {
  const filosim::Scene scene = filosim::parse_scene(R"(format = 1
[scene]
seed = 1
frames = 1
domain = { min = ["0 um", "0 um", "0 um"], max = ["10 um", "10 um", "10 um"] }
[effects]
mechanics = false
texture = false
[materials.m]
young = "1 kPa"
poisson = 0.3
[[cell]]
material = "m"
body = { center = ["5 um", "5 um", "5 um"], radius = "2 um" }
)",
                                                    "consumer.toml", ".");
  std::printf(
      "%zu cell, Young's modulus %s\n", scene.cells.size(),
      filosim::format_quantity(scene.material("m").young_pa, filosim::Dimension::pressure).c_str());
  return scene.cells.size() == 1 && scene.material("m").young_pa == 1000.0 ? 0 : 1;
}
