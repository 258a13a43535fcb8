#pragma once
// Isotropic linear elasticity: the Lamé parameters of a Material (paper Sect. 2.2: the body and
// the filopodia are parametrised by Young's modulus and Poisson's ratio).
namespace filosim {

struct LameParameters {
  double lambda_pa = 0.0;  ///< first Lamé parameter λ = Eν / ((1 + ν)(1 − 2ν)) [Pa]
  double mu_pa = 0.0;      ///< shear modulus μ = E / (2(1 + ν)) [Pa], > 0
};

/// young_pa: E [Pa], > 0; poisson: ν, in (−1, 0.5). Throws NumericalError otherwise (the scene
/// loader has already validated user input, so a bad value here is a programming error that
/// must not go on silently).
LameParameters lame_parameters(double young_pa, double poisson);

}  // namespace filosim
