#include "render/BodyShapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace twh::render {
namespace {

constexpr float kAdultHeight = 172.0f;

struct Context {
  const Skeleton& skeleton;
  const SkeletonRoles& roles;
  const BindPositions& bind;
  const BodyFrame& frame;
  std::vector<BodyPart> parts;
  float hipsHeight = 0.0f;
  float neckHeight = 0.0f;
  float torsoDepth = 0.0f; ///< mean forward coordinate of the spine joints
};

glm::vec3 joint(const Context& context, int j) {
  return context.bind.joints[std::size_t(j)];
}

HandSide sideOf(const Context& context, int j) {
  const BodySide side = context.roles.joints[std::size_t(j)].side;
  if (side != BodySide::Center) return side == BodySide::Left ? HandSide::Left : HandSide::Right;
  const glm::vec3 centre = joint(context, 0);
  return glm::dot(joint(context, j) - centre, context.frame.left) >= 0.0f ? HandSide::Left
                                                                          : HandSide::Right;
}

/// End points of a joint's outgoing bones: children first, then end sites.
std::vector<glm::vec3> targets(const Context& context, int j) {
  std::vector<glm::vec3> out;
  for (int c : context.skeleton.children(j))
    if (context.parts[std::size_t(c)] != BodyPart::Skipped) out.push_back(joint(context, c));
  for (std::size_t e = 0; e < context.skeleton.endSites.size(); ++e)
    if (context.skeleton.endSites[e].parent == j) out.push_back(context.bind.endSites[e]);
  return out;
}

/// Torso half-width and half-depth in centimetres at height fraction h (0 hips, 1 neck).
glm::vec2 torsoRadius(float h) {
  static constexpr std::array<std::array<float, 3>, 6> kProfile = {{
      {0.00f, 13.6f, 9.6f},
      {0.20f, 13.0f, 9.4f},
      {0.42f, 13.6f, 9.8f},
      {0.70f, 15.2f, 10.6f},
      {0.88f, 14.0f, 9.6f},
      {1.00f, 6.5f, 6.0f},
  }};
  h = std::clamp(h, 0.0f, 1.0f);
  for (std::size_t i = 1; i < kProfile.size(); ++i) {
    if (h <= kProfile[i][0]) {
      const auto& a = kProfile[i - 1];
      const auto& b = kProfile[i];
      const float t = (h - a[0]) / (b[0] - a[0]);
      return {a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
    }
  }
  return {kProfile.back()[1], kProfile.back()[2]};
}

SegmentShape tube(int bone, glm::vec3 a, glm::vec3 b, glm::vec2 ra, glm::vec2 rb,
                  glm::vec3 widthHint) {
  SegmentShape shape;
  shape.bone = bone;
  shape.start = a;
  shape.end = b;
  shape.startRadius = ra;
  shape.endRadius = rb;
  shape.startCap = 0.5f * (ra.x + ra.y);
  shape.endCap = 0.5f * (rb.x + rb.y);
  shape.widthHint = widthHint;
  return shape;
}

/// Across the palm of the hand at joint `hand`, from the little finger toward the index
/// finger (or the frame's forward direction when the hand has no such fingers).
glm::vec3 palmAcross(const Context& context, int hand) {
  glm::vec3 index{0.0f}, pinky{0.0f};
  bool hasIndex = false, hasPinky = false;
  for (int c : context.skeleton.children(hand)) {
    const BodyPart part = context.parts[std::size_t(c)];
    if (part == BodyPart::Index) index = joint(context, c), hasIndex = true;
    if (part == BodyPart::Pinky) pinky = joint(context, c), hasPinky = true;
  }
  return hasIndex && hasPinky && glm::length(index - pinky) > 1e-4f ? glm::normalize(index - pinky)
                                                                    : context.frame.forward;
}

/// Finger width (half, cm) at the start of phalanx `depth` (0 nearest the palm).
float fingerRadius(BodyPart part, int depth) {
  float base = 0.95f;
  if (part == BodyPart::Middle) base = 1.0f;
  if (part == BodyPart::Ring) base = 0.92f;
  if (part == BodyPart::Pinky) base = 0.8f;
  if (part == BodyPart::Thumb) {
    static constexpr std::array<float, 5> kThumb = {1.6f, 1.3f, 1.12f, 1.0f, 0.9f};
    return kThumb[std::size_t(std::min(depth, 4))];
  }
  static constexpr std::array<float, 4> kTaper = {1.0f, 0.9f, 0.84f, 0.76f};
  return base * kTaper[std::size_t(std::min(depth, 3))];
}

int fingerDepth(const Context& context, int j) {
  int depth = 0;
  const BodyPart part = context.parts[std::size_t(j)];
  for (int p = context.skeleton.parents[std::size_t(j)];
       p >= 0 && context.parts[std::size_t(p)] == part;
       p = context.skeleton.parents[std::size_t(p)])
    ++depth;
  return depth;
}

void addHead(const Context& context, int j, std::vector<SegmentShape>& out) {
  const float u = context.frame.unit;
  const std::vector<glm::vec3> ends = targets(context, j);
  const glm::vec3 base = joint(context, j);
  glm::vec3 top = base + context.frame.up * (20.0f * u);
  for (const glm::vec3& end : ends)
    if (glm::length(end - base) > 8.0f * u) top = end;
  const glm::vec3 up = glm::normalize(top - base);
  glm::vec3 forward = context.frame.forward - up * glm::dot(context.frame.forward, up);
  forward = glm::normalize(forward);
  const glm::vec3 centre = base + (top - base) * 0.5f + forward * (2.0f * u);
  SegmentShape skull = tube(j, centre - up * (0.5f * u), centre + up * (0.5f * u),
                            {7.8f * u, 9.6f * u}, {7.8f * u, 9.6f * u}, context.frame.left);
  skull.startCap = 11.0f * u;
  skull.endCap = 11.0f * u;
  skull.around = 28;
  out.push_back(skull);
  SegmentShape jaw = tube(j, centre - up * (4.0f * u) + forward * (1.0f * u),
                          centre - up * (7.5f * u) + forward * (4.5f * u), {6.0f * u, 5.5f * u},
                          {3.6f * u, 3.2f * u}, context.frame.left);
  out.push_back(jaw);
  SegmentShape nose = tube(j, centre + forward * (8.6f * u) - up * (0.5f * u),
                           centre + forward * (10.2f * u) - up * (3.0f * u), {0.7f * u, 0.8f * u},
                           {1.1f * u, 1.1f * u}, context.frame.left);
  nose.around = 12;
  out.push_back(nose);
}

void addPelvis(const Context& context, int j, std::vector<SegmentShape>& out) {
  const float u = context.frame.unit;
  // The thighs hanging from the pelvis, also through zero-length helpers (CMU's LHipJoint).
  glm::vec3 hips{0.0f};
  int thighs = 0;
  for (std::size_t k = std::size_t(j) + 1; k < context.skeleton.jointCount(); ++k) {
    if (context.parts[k] != BodyPart::Thigh) continue;
    int above = context.skeleton.parents[k];
    while (above >= 0 && context.parts[std::size_t(above)] == BodyPart::Skipped)
      above = context.skeleton.parents[std::size_t(above)];
    if (above == j) hips += joint(context, int(k)), ++thighs;
  }
  const glm::vec3 top = joint(context, j) + context.frame.up * (1.0f * u);
  const glm::vec3 bottom = thighs ? hips / float(thighs) : top - context.frame.up * (8.0f * u);
  // On the torso's front-to-back line, so that belly and hips join without a step.
  auto onLine = [&](glm::vec3 p) {
    const glm::vec3 forward = context.frame.forward;
    return p + forward * (context.torsoDepth + 3.0f * u - glm::dot(p, forward));
  };
  SegmentShape pelvis = tube(j, onLine(bottom), onLine(top), {14.0f * u, 9.8f * u},
                             {13.6f * u, 9.6f * u}, context.frame.left);
  pelvis.startCap = 8.0f * u;
  pelvis.endCap = 6.0f * u;
  pelvis.around = 28;
  out.push_back(pelvis);
}

void addPalm(const Context& context, int j, std::vector<SegmentShape>& out) {
  const float u = context.frame.unit;
  glm::vec3 knuckles{0.0f};
  int count = 0;
  for (int c : context.skeleton.children(j)) {
    const BodyPart part = context.parts[std::size_t(c)];
    if (isFinger(part) && part != BodyPart::Thumb) knuckles += joint(context, c), ++count;
  }
  const glm::vec3 wrist = joint(context, j);
  const std::vector<glm::vec3> ends = targets(context, j);
  glm::vec3 end = count ? knuckles / float(count) : (ends.empty() ? wrist : ends.front());
  if (glm::length(end - wrist) < 1.0f * u) return;
  SegmentShape palm =
      tube(j, wrist, end, {3.2f * u, 1.6f * u}, {4.2f * u, 1.3f * u}, palmAcross(context, j));
  palm.startCap = 1.6f * u;
  palm.endCap = 1.3f * u;
  palm.around = 24;
  palm.hand = sideOf(context, j);
  out.push_back(palm);
}

void addFinger(const Context& context, int j, std::vector<SegmentShape>& out) {
  const float u = context.frame.unit;
  const BodyPart part = context.parts[std::size_t(j)];
  const int depth = fingerDepth(context, j);
  int hand = context.skeleton.parents[std::size_t(j)];
  while (hand >= 0 && isFinger(context.parts[std::size_t(hand)]))
    hand = context.skeleton.parents[std::size_t(hand)];
  const glm::vec3 across = hand >= 0 ? palmAcross(context, hand) : context.frame.forward;
  const float r0 = fingerRadius(part, depth) * u;
  const float r1 = fingerRadius(part, depth + 1) * u;
  const float flat = part == BodyPart::Thumb ? 0.9f : 0.82f;
  for (const glm::vec3& end : targets(context, j)) {
    if (glm::length(end - joint(context, j)) < 0.2f * u) continue;
    SegmentShape finger = tube(j, joint(context, j), end, {r0, r0 * flat}, {r1, r1 * flat}, across);
    finger.around = 14;
    finger.hand = sideOf(context, j);
    out.push_back(finger);
  }
}

void addFoot(const Context& context, int j, std::vector<SegmentShape>& out) {
  const float u = context.frame.unit;
  const glm::vec3 ankle = joint(context, j);
  for (const glm::vec3& toe : targets(context, j)) {
    if (glm::length(toe - ankle) < 4.0f * u) continue;
    const glm::vec3 heel =
        ankle - context.frame.up * (3.4f * u) - context.frame.forward * (2.5f * u);
    const glm::vec3 tip = toe + context.frame.up * (1.7f * u) - context.frame.forward * (1.0f * u);
    SegmentShape foot =
        tube(j, heel, tip, {3.4f * u, 2.9f * u}, {4.2f * u, 1.7f * u}, context.frame.left);
    foot.startCap = 3.2f * u;
    foot.endCap = 2.8f * u;
    out.push_back(foot);
  }
}

/// The tube of joint j toward `end` for limbs, torso and unknown joints.
void addLimb(const Context& context, int j, int child, glm::vec3 end,
             std::vector<SegmentShape>& out) {
  const float u = context.frame.unit;
  const glm::vec3 start = joint(context, j);
  const float length = glm::length(end - start);
  if (length < 0.3f * u) return;
  const BodyPart part = context.parts[std::size_t(j)];
  const BodyPart next = child >= 0 ? context.parts[std::size_t(child)] : BodyPart::Other;
  const glm::vec3 across = context.frame.forward;
  const glm::vec3 side = context.frame.left;
  switch (part) {
  case BodyPart::Spine:
  case BodyPart::Neck: {
    if (next == BodyPart::Shoulder) return;
    const float span = std::max(context.neckHeight - context.hipsHeight, 1e-3f);
    auto h = [&](glm::vec3 p) {
      return (glm::dot(p, context.frame.up) - context.hipsHeight) / span;
    };
    if (part == BodyPart::Neck) {
      out.push_back(tube(j, start + across * (1.0f * u), end + across * (1.0f * u),
                         {5.4f * u, 5.6f * u}, {5.0f * u, 5.4f * u}, side));
      return;
    }
    // All torso pieces share one straight front-to-back line so that they join without steps.
    auto onLine = [&](glm::vec3 p) {
      return p + across * (context.torsoDepth + 3.0f * u - glm::dot(p, across));
    };
    SegmentShape torso = tube(j, onLine(start), onLine(end), torsoRadius(h(start)) * u,
                              torsoRadius(h(end)) * u, side);
    torso.around = 28;
    torso.startCap = 0.9f * torso.startRadius.y;
    torso.endCap = 0.9f * torso.endRadius.y;
    out.push_back(torso);
    return;
  }
  case BodyPart::Shoulder:
    if (next == BodyPart::UpperArm)
      out.push_back(tube(j, start, end, {5.6f * u, 5.6f * u}, {5.4f * u, 5.4f * u}, across));
    else
      out.push_back(tube(j, start, end, {5.0f * u, 4.6f * u}, {5.4f * u, 5.4f * u}, across));
    return;
  case BodyPart::UpperArm:
    out.push_back(tube(j, start, end, {5.0f * u, 5.0f * u}, {3.9f * u, 3.8f * u}, across));
    return;
  case BodyPart::Forearm:
    out.push_back(tube(j, start, end, {4.0f * u, 3.7f * u}, {2.9f * u, 2.1f * u}, across));
    return;
  case BodyPart::Wrist:
    out.push_back(tube(j, start, end, {2.9f * u, 2.1f * u}, {2.8f * u, 1.8f * u}, across));
    return;
  case BodyPart::Thigh:
    out.push_back(tube(j, start, end, {7.6f * u, 7.8f * u}, {5.0f * u, 5.3f * u}, side));
    return;
  case BodyPart::Shin: {
    const glm::vec3 calf = start + (end - start) * 0.3f;
    out.push_back(tube(j, start, calf, {5.0f * u, 5.1f * u}, {5.2f * u, 5.6f * u}, side));
    out.push_back(tube(j, calf, end, {5.2f * u, 5.6f * u}, {3.3f * u, 3.5f * u}, side));
    return;
  }
  case BodyPart::Toe: {
    // Toe joints lie on the sole (the tip touches the ground): the toes sit on top of them.
    const glm::vec3 up = context.frame.up;
    out.push_back(tube(j, start + up * (1.6f * u), end + up * (1.4f * u), {3.8f * u, 1.6f * u},
                       {3.4f * u, 1.4f * u}, side));
    return;
  }
  default: {
    const float r = std::clamp(0.12f * length, 0.6f * u, 6.0f * u);
    out.push_back(tube(j, start, end, {r, r}, {0.8f * r, 0.8f * r}, side));
    return;
  }
  }
}

Context makeContext(const Skeleton& skeleton, const SkeletonRoles& roles, const BindPositions& bind,
                    const BodyFrame& frame) {
  Context context{skeleton, roles, bind, frame, bodyParts(skeleton, roles), 0.0f, 0.0f};
  float top = frame.floor;
  for (const glm::vec3& p : bind.joints)
    top = std::max(top, glm::dot(p, frame.up));
  context.hipsHeight = frame.floor + 0.53f * (top - frame.floor);
  context.neckHeight = frame.floor + 0.85f * (top - frame.floor);
  bool haveHips = false, haveNeck = false;
  int spines = 0;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    if (context.parts[j] == BodyPart::Spine)
      context.torsoDepth += glm::dot(bind.joints[j], frame.forward), ++spines;
  if (spines) context.torsoDepth /= float(spines);
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const float height = glm::dot(bind.joints[j], frame.up);
    if (context.parts[j] == BodyPart::Hips && !haveHips)
      context.hipsHeight = height, haveHips = true;
    if (context.parts[j] == BodyPart::Neck && !haveNeck)
      context.neckHeight = height, haveNeck = true;
  }
  return context;
}

} // namespace

BindPositions bindPositions(const Skeleton& skeleton) {
  BindPositions bind;
  bind.joints.resize(skeleton.jointCount());
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.parents[j];
    const glm::vec3 offset(skeleton.offsets[j]);
    bind.joints[j] = parent >= 0 ? bind.joints[std::size_t(parent)] + offset : offset;
  }
  for (const EndSite& site : skeleton.endSites)
    bind.endSites.push_back(bind.joints[std::size_t(site.parent)] + glm::vec3(site.offset));
  return bind;
}

BodyFrame bodyFrame(const Skeleton& skeleton, const SkeletonRoles& roles, const BindPositions& bind,
                    double floor) {
  BodyFrame frame;
  frame.floor = float(floor);
  float low = bind.joints.empty() ? 0.0f : bind.joints.front().y;
  float high = low;
  for (const auto* list : {&bind.joints, &bind.endSites})
    for (const glm::vec3& p : *list)
      low = std::min(low, p.y), high = std::max(high, p.y);
  const bool wholeBody =
      roles.head >= 0 && (!roles.feet[kLeft].empty() || !roles.feet[kRight].empty());
  frame.unit = wholeBody ? std::max(high - low, 1e-6f) / kAdultHeight : float(roles.unitPerCm);
  // Along the feet (ankle to toes) in the bind pose's own floats; the roles' forward without feet.
  glm::vec3 toes{0.0f};
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    if (roles.joints[j].role != JointRole::Foot) continue;
    for (std::size_t e = 0; e < skeleton.endSites.size(); ++e)
      if (skeleton.endSites[e].parent == int(j)) toes += bind.endSites[e] - bind.joints[j];
    for (int c : skeleton.children(int(j)))
      toes += bind.joints[std::size_t(c)] - bind.joints[j];
  }
  if (glm::length(toes) < 1e-4f) toes = glm::vec3(roles.forward);
  toes.y = 0.0f;
  if (glm::length(toes) > 1e-4f) frame.forward = glm::normalize(toes);
  frame.left = glm::normalize(glm::cross(frame.up, frame.forward));
  return frame;
}

std::vector<SegmentShape> bodyShapes(const Skeleton& skeleton, const SkeletonRoles& roles,
                                     const BindPositions& bind, const BodyFrame& frame) {
  const Context context = makeContext(skeleton, roles, bind, frame);
  std::vector<SegmentShape> out;
  for (std::size_t jj = 0; jj < skeleton.jointCount(); ++jj) {
    const int j = int(jj);
    const BodyPart part = context.parts[jj];
    const int parent = skeleton.parents[jj];
    const BodyPart parentPart =
        parent >= 0 ? context.parts[std::size_t(parent)] : BodyPart::Skipped;
    switch (part) {
    case BodyPart::Skipped:
      continue;
    case BodyPart::Hips:
      if (parentPart != BodyPart::Hips) addPelvis(context, j, out);
      continue;
    case BodyPart::Head:
      if (parentPart != BodyPart::Head) addHead(context, j, out);
      continue;
    case BodyPart::Hand:
      addPalm(context, j, out);
      continue;
    case BodyPart::Foot:
      addFoot(context, j, out);
      continue;
    default:
      break;
    }
    if (isFinger(part)) {
      addFinger(context, j, out);
      continue;
    }
    for (int c : skeleton.children(j))
      if (context.parts[std::size_t(c)] != BodyPart::Skipped)
        addLimb(context, j, c, bind.joints[std::size_t(c)], out);
    for (std::size_t e = 0; e < skeleton.endSites.size(); ++e)
      if (skeleton.endSites[e].parent == j) addLimb(context, j, -1, bind.endSites[e], out);
  }
  return out;
}

std::vector<SegmentShape> skeletonShapes(const Skeleton& skeleton, const SkeletonRoles& roles,
                                         const BindPositions& bind, const BodyFrame& frame) {
  const Context context = makeContext(skeleton, roles, bind, frame);
  const float u = frame.unit;
  std::vector<SegmentShape> out;
  auto drawn = [&](int j) { return context.parts[std::size_t(j)] != BodyPart::Skipped; };
  for (std::size_t jj = 0; jj < skeleton.jointCount(); ++jj) {
    const int j = int(jj);
    if (!drawn(j)) continue;
    const bool small = isFinger(context.parts[jj]) || context.parts[jj] == BodyPart::Hand;
    const float ball = (small ? 0.55f : 1.5f) * u;
    SegmentShape joint =
        tube(j, bind.joints[jj], bind.joints[jj], {ball, ball}, {ball, ball}, frame.left);
    joint.around = 12;
    out.push_back(joint);
    for (const glm::vec3& end : targets(context, j)) {
      const float length = glm::length(end - bind.joints[jj]);
      if (length < 0.3f * u) continue;
      const float r = std::clamp(0.09f * length, 0.25f * u, (small ? 0.5f : 1.6f) * u);
      SegmentShape bone = tube(j, bind.joints[jj], end, {r, r}, {0.35f * r, 0.35f * r}, frame.left);
      bone.startCap = 0.8f * r;
      bone.endCap = 0.35f * r;
      bone.around = 4;
      bone.hand = small ? sideOf(context, j) : HandSide::None;
      out.push_back(bone);
    }
  }
  return out;
}

} // namespace twh::render
