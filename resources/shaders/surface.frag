#version 330 core
// A matte skin-like surface: key light, cool fill, hemisphere ambient, soft rim.
in vec3 vWorld;
in vec3 vNormal;

uniform vec4 uColour;   // linear RGB and alpha
uniform vec3 uEye;
uniform vec3 uKeyDirection;  // toward the key light
uniform vec3 uFillDirection; // toward the fill light
uniform float uFloor;        // floor height, for the darkening near the ground
uniform float uUnit;         // scene units per centimetre

out vec4 fragColour;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vWorld);
  float key = max(dot(n, uKeyDirection), 0.0);
  float fill = max(dot(n, uFillDirection), 0.0);
  vec3 sky = vec3(0.62, 0.66, 0.74);
  vec3 ground = vec3(0.30, 0.27, 0.25);
  vec3 ambient = mix(ground, sky, 0.5 + 0.5 * n.y);
  float nearFloor = clamp((vWorld.y - uFloor) / (25.0 * uUnit), 0.0, 1.0);
  ambient *= mix(0.55, 1.0, nearFloor);
  vec3 h = normalize(uKeyDirection + v);
  // Powers by multiplication: a software rasteriser pays for pow() on every pixel.
  float highlight = max(dot(n, h), 0.0);
  highlight *= highlight; // ^2
  highlight *= highlight; // ^4
  highlight *= highlight; // ^8
  highlight *= highlight; // ^16
  highlight *= highlight; // ^32
  float specular = highlight * 0.12 * key;
  float edge = 1.0 - max(dot(n, v), 0.0);
  float rim = edge * edge * edge * 0.18;
  vec3 light = ambient * 0.55 + key * vec3(1.0, 0.96, 0.90) * 0.85 + fill * vec3(0.75, 0.82, 1.0) * 0.22;
  vec3 colour = uColour.rgb * light + vec3(specular) + rim * sky;
  fragColour = vec4(pow(clamp(colour, 0.0, 1.0), vec3(1.0 / 2.2)), uColour.a);
}
