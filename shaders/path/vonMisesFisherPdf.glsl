/*
description: The von Mises-Fisher lobe's density per solid angle of direction w, around mu with sharpness kappa
use: float vonMisesFisherPdf(vec3 mu, vec3 w, float kappa)
options: none
exact: kappa e^(kappa (mu.w - 1)) / (2 pi (1 - e^(-2 kappa))), up to float32 rounding; integrates to 1 over the
  sphere
range: |mu| = |w| = 1; kappa > 0
source: Fisher, "Dispersion on a sphere", Proc. Royal Society A 217, 1953
*/
float vonMisesFisherPdf(vec3 mu, vec3 w, float kappa) {
  return kappa * exp(kappa * (dot(mu, w) - 1.0)) / (6.28318530718 * (1.0 - exp(-2.0 * kappa)));
}
#pragma glslify: export(vonMisesFisherPdf)
