#include "shading/microfacet_terms.h"

#include "shading/microfacet_distribution.h"

namespace valgus::shading {

FresnelTerms fresnel_terms(const Material& m) {
  FresnelTerms f;
  f.model = m.fresnel;
  f.f0 = m.f0;
  f.eta = 1.0f / m.ior;
  f.n = m.eta;
  f.k = m.kappa;
  if (m.fresnel == FresnelModel::conductor && m.metal != Metal::none) f.metal = &metal_table(m.metal);
  return f;
}

MicrofacetTerms microfacet_terms(const Material& m) {
  MicrofacetTerms t;
  t.rho_d = m.k_d * m.diffuse / kPi;
  t.k_s = m.k_s;
  if (m.model == ReflectionModel::cook_torrance_1982) {
    // The paper's model: Beckmann D of slope m, V-cavity G.
    t.alpha = m.slope;
    t.distribution = MicrofacetDistribution::beckmann;
    t.masking = MaskingShadowing::v_cavity;
  } else {
    t.alpha = m.roughness * m.roughness;
    t.distribution = m.distribution;
    t.masking = m.masking;
  }
  t.fresnel = fresnel_terms(m);
  t.base_color = m.base_color;
  t.metallic = m.metallic;
  return t;
}

}  // namespace valgus::shading
