#include "aimpc/sim/door_scene.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::sim {
namespace {

constexpr const char* kFramePrefix = "door_frame_";
constexpr const char* kHandleGeomPrefix = "door_handle_";

bool hasPrefix(const char* name, const char* prefix) {
  return name && std::strncmp(name, prefix, std::strlen(prefix)) == 0;
}

int requireId(const mjModel* m, int type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw MujocoError(fmt::format("door scene: the model has no {} '{}'", what, name));
  return id;
}

bool isIdentityQuat(const mjtNum* q) {
  return q[0] == 1.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0;
}

// q1 and q2 describe the same rotation (to rounding).
bool sameRotation(const mjtNum* q1, const mjtNum* q2) {
  const double dot = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3];
  return std::abs(std::abs(dot) - 1.0) < 1e-9;
}

mjtByte sameFrame(const mjtNum* pos, const mjtNum* quat, const mjtNum* ipos, const mjtNum* iquat) {
  if (pos[0] == 0.0 && pos[1] == 0.0 && pos[2] == 0.0 && isIdentityQuat(quat)) return 1;
  if (pos[0] == ipos[0] && pos[1] == ipos[1] && pos[2] == ipos[2] && quat[0] == iquat[0] &&
      quat[1] == iquat[1] && quat[2] == iquat[2] && quat[3] == iquat[3])
    return 2;
  return 0;
}

struct DoorIds {
  int leaf = -1, hinge = -1, dof = -1, qpos = -1, leaf_geom = -1, handle_site = -1, box = -1,
      box_geom = -1;
  std::vector<int> frame_geoms, handle_geoms;
};

DoorIds findDoor(const mjModel* m) {
  DoorIds ids;
  ids.leaf = requireId(m, mjOBJ_BODY, "door_leaf", "body");
  ids.hinge = requireId(m, mjOBJ_JOINT, "door_hinge", "joint");
  ids.leaf_geom = requireId(m, mjOBJ_GEOM, "door_leaf_geom", "geom");
  ids.handle_site = requireId(m, mjOBJ_SITE, "door_handle", "site");
  ids.box = requireId(m, mjOBJ_BODY, "door_box", "body");
  ids.box_geom = requireId(m, mjOBJ_GEOM, "door_box_geom", "geom");
  if (m->jnt_type[ids.hinge] != mjJNT_HINGE || m->jnt_bodyid[ids.hinge] != ids.leaf)
    throw MujocoError("door scene: joint 'door_hinge' must be a hinge of body 'door_leaf'");
  if (m->body_jntnum[ids.leaf] != 1)
    throw MujocoError("door scene: body 'door_leaf' must have exactly one joint (door_hinge)");
  if (m->body_parentid[ids.leaf] != 0)
    throw MujocoError("door scene: body 'door_leaf' must be a child of the world");
  if (m->body_parentid[ids.box] != ids.leaf)
    throw MujocoError("door scene: body 'door_box' must be a child of 'door_leaf'");
  if (m->geom_bodyid[ids.leaf_geom] != ids.leaf || m->geom_type[ids.leaf_geom] != mjGEOM_BOX)
    throw MujocoError("door scene: geom 'door_leaf_geom' must be a box of body 'door_leaf'");
  if (m->geom_bodyid[ids.box_geom] != ids.box || m->geom_type[ids.box_geom] != mjGEOM_BOX)
    throw MujocoError("door scene: geom 'door_box_geom' must be a box of body 'door_box'");
  if (m->site_bodyid[ids.handle_site] != ids.leaf)
    throw MujocoError("door scene: site 'door_handle' must belong to body 'door_leaf'");
  ids.dof = m->jnt_dofadr[ids.hinge];
  ids.qpos = m->jnt_qposadr[ids.hinge];
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (hasPrefix(name, kFramePrefix)) ids.frame_geoms.push_back(g);
    if (hasPrefix(name, kHandleGeomPrefix) && m->geom_bodyid[g] == ids.leaf)
      ids.handle_geoms.push_back(g);
  }
  return ids;
}

void checkValue(const std::optional<double>& v, const char* field, bool positive) {
  if (!v) return;
  if (!std::isfinite(*v) || *v < 0.0 || (positive && *v == 0.0))
    throw std::invalid_argument(fmt::format("DoorSceneParameters.{} = {}: must be finite and {}",
                                            field, *v, positive ? "> 0" : ">= 0"));
}

// Principal moments of a uniform solid box of half sizes h and mass mass.
void boxInertia(double mass, const mjtNum* h, mjtNum* inertia) {
  inertia[0] = mass * (h[1] * h[1] + h[2] * h[2]) / 3.0;
  inertia[1] = mass * (h[0] * h[0] + h[2] * h[2]) / 3.0;
  inertia[2] = mass * (h[0] * h[0] + h[1] * h[1]) / 3.0;
}

double boxRbound(const mjtNum* h) {
  return std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
}

// Quaternion of M R M for M = diag(1, -1, 1): the rotation seen in the mirror y -> -y.
void mirrorQuat(mjtNum* q) {
  q[1] = -q[1];
  q[3] = -q[3];
}

// Mirrors the door (hinge_side -1) about the vertical plane through the handle across the leaf,
// then turns it by yaw about the vertical through the handle (see DoorSceneParameters).
void placeDoor(mjModel* m, const DoorIds& ids, int hinge_side, double yaw) {
  const int leaf = ids.leaf, box = ids.box;
  mjtNum* bpos = m->body_pos + 3 * leaf;
  mjtNum* bquat = m->body_quat + 4 * leaf;
  mjtNum handle[3], leaf_y[3];
  const mjtNum unit_y[3] = {0.0, 1.0, 0.0};
  mju_rotVecQuat(handle, m->site_pos + 3 * ids.handle_site, bquat);
  mju_addTo3(handle, bpos);
  mju_rotVecQuat(leaf_y, unit_y, bquat);
  if (hinge_side < 0) {
    // every frame below the leaf: positions y -> -y, rotations M R M; the hinge axis is a
    // pseudo-vector (a' = -M a), so a positive angle still opens the door away from the robot
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == leaf || m->geom_bodyid[g] == box) {
        m->geom_pos[3 * g + 1] *= -1.0;
        mirrorQuat(m->geom_quat + 4 * g);
      }
    for (int s = 0; s < m->nsite; ++s)
      if (m->site_bodyid[s] == leaf || m->site_bodyid[s] == box) {
        m->site_pos[3 * s + 1] *= -1.0;
        mirrorQuat(m->site_quat + 4 * s);
      }
    for (const int b : {leaf, box}) {
      m->body_ipos[3 * b + 1] *= -1.0;
      mirrorQuat(m->body_iquat + 4 * b);
    }
    m->body_pos[3 * box + 1] *= -1.0;
    mirrorQuat(m->body_quat + 4 * box);
    mjtNum* axis = m->jnt_axis + 3 * ids.hinge;
    m->jnt_pos[3 * ids.hinge + 1] *= -1.0;
    axis[0] = -axis[0];
    axis[2] = -axis[2];
    // the leaf's origin and the world frame geoms mirror about the plane through the handle
    // with normal leaf_y (aligned boxes keep their rotation)
    const auto mirror = [&](mjtNum* p) {
      mjtNum rel[3];
      mju_sub3(rel, p, handle);
      const mjtNum d = mju_dot3(rel, leaf_y);
      for (int k = 0; k < 3; ++k)
        p[k] -= 2.0 * d * leaf_y[k];
    };
    mirror(bpos);
    for (const int g : ids.frame_geoms)
      mirror(m->geom_pos + 3 * g);
  }
  if (yaw != 0.0) {
    mjtNum turn[4];
    const mjtNum z[3] = {0.0, 0.0, 1.0};
    mju_axisAngle2Quat(turn, z, yaw);
    const auto place = [&](mjtNum* p, mjtNum* q) {
      mjtNum rel[3], rotated[3], q_new[4];
      mju_sub3(rel, p, handle);
      mju_rotVecQuat(rotated, rel, turn);
      mju_add3(p, handle, rotated);
      mju_mulQuat(q_new, turn, q);
      mju_copy4(q, q_new);
    };
    place(bpos, bquat);
    for (const int g : ids.frame_geoms)
      place(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
  }
}

// The new world pose of every frame geom (centre, half sizes), computed before any edit.
struct FrameBox {
  int geom;
  std::array<double, 3> pos, size;
};

}  // namespace

DoorSceneParameters lightDoorParameters() {
  return {};
}

DoorSceneParameters heavyDoorParameters() {
  DoorSceneParameters p;
  p.box_mass = 4.2;
  p.hinge_damping = 30.0;
  p.hinge_frictionloss = 9.5;
  return p;
}

void applyDoorParameters(mjModel* m, const DoorSceneParameters& p) {
  // ---- validate everything first (no edit before the last throw) ----
  checkValue(p.leaf_mass, "leaf_mass", true);
  checkValue(p.leaf_width, "leaf_width", true);
  checkValue(p.leaf_height, "leaf_height", true);
  checkValue(p.box_mass, "box_mass", false);
  checkValue(p.hinge_damping, "hinge_damping", false);
  checkValue(p.hinge_frictionloss, "hinge_frictionloss", false);
  checkValue(p.hinge_stiffness, "hinge_stiffness", false);
  checkValue(p.handle_radius, "handle_radius", true);
  checkValue(p.handle_height, "handle_height", true);
  if (p.hinge_side != 1 && p.hinge_side != -1)
    throw std::invalid_argument(fmt::format(
        "DoorSceneParameters.hinge_side = {}: must be +1 (left) or -1 (right)", p.hinge_side));
  if (!std::isfinite(p.yaw) || std::abs(p.yaw) > 0.5 * M_PI)
    throw std::invalid_argument(
        fmt::format("DoorSceneParameters.yaw = {}: must be finite and within +-pi/2", p.yaw));
  if (p.box_position && !p.box_position->allFinite())
    throw std::invalid_argument(
        fmt::format("DoorSceneParameters.box_position = ({}, {}, {}): must be finite",
                    (*p.box_position)[0], (*p.box_position)[1], (*p.box_position)[2]));

  const DoorIds ids = findDoor(m);
  const bool geometry = p.leaf_width || p.leaf_height || p.handle_radius;
  const bool placed = p.hinge_side != 1 || p.yaw != 0.0;
  if (placed)
    for (const int g : ids.frame_geoms)
      if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_BOX ||
          !sameRotation(m->geom_quat + 4 * g, m->body_quat + 4 * ids.leaf))
        throw MujocoError(fmt::format(
            "door scene: frame geom '{}' must be a world box aligned with the closed leaf",
            mj_id2name(m, mjOBJ_GEOM, g)));
  const bool leaf_inertia = geometry || p.leaf_mass;

  mjtNum* lpos = m->geom_pos + 3 * ids.leaf_geom;
  mjtNum* lsize = m->geom_size + 3 * ids.leaf_geom;
  mjtNum* hsite = m->site_pos + 3 * ids.handle_site;
  if (leaf_inertia && !isIdentityQuat(m->geom_quat + 4 * ids.leaf_geom))
    throw MujocoError("door scene: geom 'door_leaf_geom' must be aligned with the leaf frame");
  if (leaf_inertia && m->body_simple[ids.leaf])
    throw MujocoError("door scene: body 'door_leaf' is compiled as simple; cannot move its COM");

  // slab bounds in the leaf frame
  const double y_edge = lpos[1] + lsize[1];  // hinge edge
  const double z_bottom = lpos[2] - lsize[2];
  const double z_top = lpos[2] + lsize[2];
  const double w_old = 2.0 * lsize[1], h_old = 2.0 * lsize[2];
  const double w = p.leaf_width.value_or(w_old), h = p.leaf_height.value_or(h_old);
  const double r_old = std::hypot(hsite[0], hsite[1]);
  const double r = p.handle_radius.value_or(r_old);
  double handle_y = hsite[1];
  if (p.handle_radius) {
    if (hsite[1] >= 0.0)
      throw MujocoError("door scene: site 'door_handle' must lie on the leaf frame's -y side");
    if (r <= std::abs(hsite[0]))
      throw std::invalid_argument(fmt::format(
          "DoorSceneParameters.handle_radius = {}: must exceed the handle's offset {} m from the "
          "leaf plane",
          r, std::abs(hsite[0])));
    handle_y = -std::sqrt(r * r - hsite[0] * hsite[0]);
  }
  // the hinge moves by dhinge along the closed leaf's y so that the handle stays in the world
  const double dhinge = hsite[1] - handle_y;
  if (geometry) {
    // the handle must stay on the slab: hinge edge (moved with the hinge) minus the width
    if (!(y_edge - w < handle_y && handle_y < y_edge))
      throw std::invalid_argument(fmt::format(
          "DoorSceneParameters.leaf_width / handle_radius: the handle at {} m from the hinge "
          "must lie on the leaf (hinge edge at {} m, width {} m)",
          -handle_y, 0.0 - y_edge, w));
  }
  const double handle_z = p.handle_height.value_or(hsite[2]);
  if ((geometry || p.handle_height) && !(z_bottom < handle_z && handle_z < z_bottom + h))
    throw std::invalid_argument(fmt::format(
        "DoorSceneParameters.leaf_height / handle_height: the handle at height {} m must lie on "
        "the leaf (from {} m to {} m)",
        handle_z, z_bottom, z_bottom + h));

  // frame geoms: bounds in the closed-leaf frame; y bounds on the free-edge side of the slab's
  // middle follow the free edge, the others the hinge edge; z bounds above the slab's top
  // follow the top.
  std::vector<FrameBox> frame;
  if (geometry) {
    const mjtNum* bpos = m->body_pos + 3 * ids.leaf;
    const mjtNum* bquat = m->body_quat + 4 * ids.leaf;
    mjtNum bquat_inv[4];
    mju_negQuat(bquat_inv, bquat);
    const double y_mid = lpos[1];
    const double dfree = dhinge - (w - w_old);
    const double dtop = h - h_old;
    for (const int g : ids.frame_geoms) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_BOX ||
          !sameRotation(m->geom_quat + 4 * g, bquat))
        throw MujocoError(fmt::format(
            "door scene: frame geom '{}' must be a world box aligned with the closed leaf", name));
      mjtNum rel[3], local[3];
      mju_sub3(rel, m->geom_pos + 3 * g, bpos);
      mju_rotVecQuat(local, rel, bquat_inv);
      const mjtNum* s = m->geom_size + 3 * g;
      double lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        lo[k] = local[k] - s[k];
        hi[k] = local[k] + s[k];
      }
      lo[1] += lo[1] < y_mid ? dfree : dhinge;
      hi[1] += hi[1] < y_mid ? dfree : dhinge;
      if (lo[2] >= z_top) lo[2] += dtop;
      if (hi[2] >= z_top) hi[2] += dtop;
      if (!(hi[1] - lo[1] > 1e-6 && hi[2] - lo[2] > 1e-6))
        throw std::invalid_argument(fmt::format(
            "DoorSceneParameters.leaf_width / leaf_height / handle_radius: frame geom '{}' "
            "would vanish",
            name));
      FrameBox fb{g, {}, {}};
      mjtNum centre[3], world[3];
      for (int k = 0; k < 3; ++k) {
        centre[k] = 0.5 * (lo[k] + hi[k]);
        fb.size[k] = 0.5 * (hi[k] - lo[k]);
      }
      mju_rotVecQuat(world, centre, bquat);
      for (int k = 0; k < 3; ++k)
        fb.pos[k] = bpos[k] + world[k];
      frame.push_back(fb);
    }
  }

  // ---- edit ----
  const int leaf = ids.leaf, box = ids.box;
  if (geometry) {
    // slab
    lsize[1] = 0.5 * w;
    lpos[1] = y_edge - 0.5 * w;
    lsize[2] = 0.5 * h;
    lpos[2] = z_bottom + 0.5 * h;
    m->geom_rbound[ids.leaf_geom] = boxRbound(lsize);
    // handle site and handle geoms move along the leaf; the body (hinge) moves the other way
    const double dy = handle_y - hsite[1];
    hsite[1] = handle_y;
    for (const int g : ids.handle_geoms)
      m->geom_pos[3 * g + 1] += dy;
    const mjtNum shift_local[3] = {0.0, dhinge, 0.0};
    mjtNum shift[3];
    mju_rotVecQuat(shift, shift_local, m->body_quat + 4 * leaf);
    mju_addTo3(m->body_pos + 3 * leaf, shift);
    for (const FrameBox& fb : frame) {
      for (int k = 0; k < 3; ++k) {
        m->geom_pos[3 * fb.geom + k] = fb.pos[k];
        m->geom_size[3 * fb.geom + k] = fb.size[k];
      }
      m->geom_rbound[fb.geom] = boxRbound(m->geom_size + 3 * fb.geom);
    }
  }
  if (leaf_inertia) {
    if (p.leaf_mass) m->body_mass[leaf] = *p.leaf_mass;
    boxInertia(m->body_mass[leaf], lsize, m->body_inertia + 3 * leaf);
    mju_copy3(m->body_ipos + 3 * leaf, lpos);
    mju_copy4(m->body_iquat + 4 * leaf, m->geom_quat + 4 * ids.leaf_geom);
  }
  if (p.box_mass) {
    m->body_mass[box] = *p.box_mass;
    boxInertia(*p.box_mass, m->geom_size + 3 * ids.box_geom, m->body_inertia + 3 * box);
    mju_copy3(m->body_ipos + 3 * box, m->geom_pos + 3 * ids.box_geom);
    mju_copy4(m->body_iquat + 4 * box, m->geom_quat + 4 * ids.box_geom);
  }
  if (p.box_position) {
    for (int k = 0; k < 3; ++k)
      m->body_pos[3 * box + k] = (*p.box_position)[k];
  }
  if (p.handle_height) {
    const double dz = *p.handle_height - hsite[2];
    hsite[2] = *p.handle_height;
    for (const int g : ids.handle_geoms)
      m->geom_pos[3 * g + 2] += dz;
  }
  if (p.hinge_damping) m->dof_damping[ids.dof] = *p.hinge_damping;
  if (p.hinge_frictionloss) m->dof_frictionloss[ids.dof] = *p.hinge_frictionloss;
  if (p.hinge_stiffness) m->jnt_stiffness[ids.hinge] = *p.hinge_stiffness;
  if (placed) placeDoor(m, ids, p.hinge_side, p.yaw);

  // ---- derived constants ----
  for (const int b : {leaf, box}) {
    const mjtNum* ipos = m->body_ipos + 3 * b;
    const mjtNum* iquat = m->body_iquat + 4 * b;
    m->body_sameframe[b] =
        ipos[0] == 0.0 && ipos[1] == 0.0 && ipos[2] == 0.0 && isIdentityQuat(iquat);
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == b)
        m->geom_sameframe[g] = sameFrame(m->geom_pos + 3 * g, m->geom_quat + 4 * g, ipos, iquat);
  }
  for (int s = 0; s < m->nsite; ++s) {
    const int b = m->site_bodyid[s];
    if (b == leaf || b == box)
      m->site_sameframe[s] = sameFrame(m->site_pos + 3 * s, m->site_quat + 4 * s,
                                       m->body_ipos + 3 * b, m->body_iquat + 4 * b);
  }
  for (int b = 0; b < m->nbody; ++b)
    m->body_subtreemass[b] = m->body_mass[b];
  for (int b = m->nbody - 1; b > 0; --b)
    m->body_subtreemass[m->body_parentid[b]] += m->body_subtreemass[b];
  // invweight0 (constraint regularisation), dof_M0, model statistics at qpos0
  MjDataPtr scratch = makeData(m);
  mj_setConst(m, scratch.get());
}

DoorTruth doorTruth(const mjModel* m, const mjData* d) {
  const int hinge = requireId(m, mjOBJ_JOINT, "door_hinge", "joint");
  const int site = requireId(m, mjOBJ_SITE, "door_handle", "site");
  DoorTruth t;
  t.hinge = Eigen::Vector2d(d->xanchor[3 * hinge], d->xanchor[3 * hinge + 1]);
  t.handle = Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                             d->site_xpos[3 * site + 2]);
  t.radius = (t.handle.head<2>() - t.hinge).norm();
  t.angle = d->qpos[m->jnt_qposadr[hinge]];
  t.rate = d->qvel[m->jnt_dofadr[hinge]];
  return t;
}

int frameContacts(const mjModel* m, const mjData* d) {
  int n = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude != 0) continue;
    const bool f1 = hasPrefix(mj_id2name(m, mjOBJ_GEOM, c.geom1), kFramePrefix);
    const bool f2 = hasPrefix(mj_id2name(m, mjOBJ_GEOM, c.geom2), kFramePrefix);
    if (f1 != f2) ++n;
  }
  return n;
}

std::string doorModelPath() {
  return modelsDirectory() + "/truth/door.xml";
}

}  // namespace aimpc::sim
