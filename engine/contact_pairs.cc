#include "engine/contact_pairs.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "engine/mujoco_model.h"

namespace ruda {
namespace {

std::string geom_name(const mjModel* m, int g) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, g);
  return name ? std::string("'") + name + "'" : "geom " + std::to_string(g);
}

std::string pair_name(const mjModel* m, int g1, int g2) {
  return "pair " + geom_name(m, g1) + " / " + geom_name(m, g2);
}

// whether MuJoCo's dynamic collisions let geoms a and b collide (mj_contactFilter, with the
// parent filter as mj_collideGeoms applies it)
bool filter_collides(const mjModel* m, int a, int b) {
  if (!(m->geom_contype[a] & m->geom_conaffinity[b]) &&
      !(m->geom_contype[b] & m->geom_conaffinity[a]))
    return false;
  const int wa = m->body_weldid[m->geom_bodyid[a]], wb = m->body_weldid[m->geom_bodyid[b]];
  if (wa == wb) return false;
  const bool filterparent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && wa && wb;
  if (filterparent &&
      (wa == m->body_weldid[m->body_parentid[wb]] || wb == m->body_weldid[m->body_parentid[wa]]))
    return false;
  return mjCOLLISIONFUNC[std::min(m->geom_type[a], m->geom_type[b])]
                        [std::max(m->geom_type[a], m->geom_type[b])] != nullptr;
}

// whether an <exclude> names the two geoms' bodies (signature (body1 + 1) << 16 | body2 + 1,
// in either order)
bool excluded(const mjModel* m, int a, int b) {
  const int ba = m->geom_bodyid[a] + 1, bb = m->geom_bodyid[b] + 1;
  for (int e = 0; e < m->nexclude; ++e) {
    if (m->exclude_signature[e] == ((ba << 16) + bb) ||
        m->exclude_signature[e] == ((bb << 16) + ba))
      return true;
  }
  return false;
}

// the parameters of a contact between two geoms of equal priority, as mj_collideGeoms mixes
// them for a dynamic pair
struct ContactParameters {
  int condim;
  double margin, gap, friction[5], solref[mjNREF], solimp[mjNIMP];
};

ContactParameters mixed(const mjModel* m, int a, int b) {
  ContactParameters p{};
  p.condim = std::max(m->geom_condim[a], m->geom_condim[b]);
  p.margin = std::max(m->geom_margin[a], m->geom_margin[b]);
  p.gap = std::max(m->geom_gap[a], m->geom_gap[b]);
  for (int i = 0; i < 3; ++i)
    p.friction[2 * i] = std::max(m->geom_friction[3 * a + i], m->geom_friction[3 * b + i]);
  p.friction[1] = p.friction[0];
  p.friction[3] = p.friction[4];
  const double sa = m->geom_solmix[a], sb = m->geom_solmix[b];
  const double mix = sa >= mjMINVAL && sb >= mjMINVAL ? sa / (sa + sb)
                     : sa < mjMINVAL && sb < mjMINVAL ? 0.5
                     : sa < mjMINVAL                  ? 0.0
                                                      : 1.0;
  const double *ra = m->geom_solref + mjNREF * a, *rb = m->geom_solref + mjNREF * b;
  for (int i = 0; i < mjNREF; ++i)
    p.solref[i] = ra[0] > 0 && rb[0] > 0 ? mix * ra[i] + (1 - mix) * rb[i] : std::min(ra[i], rb[i]);
  for (int i = 0; i < mjNIMP; ++i)
    p.solimp[i] = mix * m->geom_solimp[mjNIMP * a + i] + (1 - mix) * m->geom_solimp[mjNIMP * b + i];
  return p;
}

// equal but for the last bits a weighted mean of equal numbers may round
bool same(double x, double y) { return std::fabs(x - y) <= 1e-12 * std::max(1.0, std::fabs(x)); }

// the first of the pair's parameters that differs from the geoms' mix, or ""
std::string differing_parameter(const mjModel* m, int k, const ContactParameters& want) {
  if (m->pair_dim[k] != want.condim) return "condim";
  if (!same(m->pair_margin[k], want.margin)) return "margin";
  if (!same(m->pair_gap[k], want.gap)) return "gap";
  for (int i = 0; i < 5; ++i)
    if (!same(m->pair_friction[5 * k + i], want.friction[i])) return "friction";
  for (int i = 0; i < mjNREF; ++i)
    if (!same(m->pair_solref[mjNREF * k + i], want.solref[i])) return "solref";
  for (int i = 0; i < mjNIMP; ++i)
    if (!same(m->pair_solimp[mjNIMP * k + i], want.solimp[i])) return "solimp";
  return {};
}

}  // namespace

void check_pairs_restate_geoms(const mjModel* m) {
  if (m->opt.collision != mjCOL_PAIR) return;
  const std::string why =
      ": with collision=\"predefined\" the pairs must be the geoms' own "
      "contacts (engine/contact_pairs.h)";
  std::set<std::pair<int, int>> listed;
  for (int k = 0; k < m->npair; ++k) {
    const int a = std::min(m->pair_geom1[k], m->pair_geom2[k]);
    const int b = std::max(m->pair_geom1[k], m->pair_geom2[k]);
    const std::string name = pair_name(m, m->pair_geom1[k], m->pair_geom2[k]);
    if (!filter_collides(m, a, b) || excluded(m, a, b))
      throw MujocoError(name + " is not a contact the geoms' contype and conaffinity allow" + why);
    if (!listed.emplace(a, b).second) throw MujocoError(name + " is listed twice" + why);
    if (m->geom_priority[a] != m->geom_priority[b])
      throw MujocoError(name + ": geoms of different priority" + why);
    if (const std::string p = differing_parameter(m, k, mixed(m, a, b)); !p.empty())
      throw MujocoError(name + " has a " + p + " other than its geoms mix to" + why);
  }
  for (int a = 0; a < m->ngeom; ++a) {
    for (int b = a + 1; b < m->ngeom; ++b) {
      if (filter_collides(m, a, b) && !excluded(m, a, b) && !listed.count({a, b}))
        throw MujocoError(pair_name(m, a, b) +
                          " collides by contype and conaffinity but is not "
                          "listed" +
                          why);
    }
  }
}

}  // namespace ruda
