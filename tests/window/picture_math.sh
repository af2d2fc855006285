# picture_math.sh - sourced by test_live.sh: measuring the chapter sketches' pictures and
# predicting them by hand (the math in the comments, no runtime code involved).
#
# Processing's default camera: eye (200, 150, E) with E = (300/2) / tan(30 deg) = 259.81,
# looking at (200, 150, 0), y down; a point (X, Y, Z) lands on screen at
#   (200 + (X - 200) * E / (E - Z), 150 + (Y - 150) * E / (E - Z)).
# The sketches draw sphere(100) at the centre (200, 150, 0).
#
# red_blob FILE T: the pixels whose red channel is >= T: "count centroid_x centroid_y max_red".
red_blob() {
  convert "$1" -alpha off -channel R -separate -depth 8 txt:- | awk -v t="$2" -F'[,: ()]+' '
    /^#/ { next }
    { r = $4 + 0; if (r > mx) mx = r; if (r >= t) { n++; sx += $1; sy += $2 } }
    END { if (n) printf "%d %.2f %.2f %d\n", n, sx / n, sy / n, mx; else printf "0 0 0 %d\n", mx }'
}
# rgb_at FILE X Y: "R G B" of one pixel.
rgb_at() {
  convert "$1" -alpha off -crop "1x1+$2+$3" -depth 8 txt:- | sed -n 's/^[^(]*(\([0-9]*\),\([0-9]*\),\([0-9]*\)).*/\1 \2 \3/p'
}

# ambient.pde's light: directionalLight(255, 255, 255, map(mouseX, 0, 400, 1, -1),
# map(mouseY, 0, 300, 1, -1), -1) on the default fill (255): red = 255 * max(0, N.L) with
# L = -d/|d| (the ambient light (128, 128, 0) times ambient (0, 128, 0) adds no red).
# predict_lit MX MY T -> "count centroid_x centroid_y" of the pixels with red >= T.
predict_lit() { ray_cast lit "$@"; }
# shininess.pde's highlight: red = 255 * max(0, N.H)^s with s = map(mouseX, 0, 400, 1, 500),
# H = normalize(L + V), L = normalize(.5, -.5, 1) (towards the light), V = towards the eye
# (fill(0, 192, 192) has no red, there is no ambient light: red is the specular term alone).
# A ray through every pixel centre is intersected with the ideal sphere;
# predict_highlight MX T -> "count centroid_x centroid_y" of the pixels with red >= T.
predict_highlight() { ray_cast highlight "$1" 0 "$2"; }

# ray_cast MODEL MX MY T: a ray through every pixel centre meets the ideal sphere; the red
# channel of MODEL (lit or highlight, above) is evaluated there.
ray_cast() {
  awk -v model="$1" -v mx="$2" -v my="$3" -v t="$4" 'BEGIN {
    E = 150 / (sin(3.14159265358979 / 6) / cos(3.14159265358979 / 6))
    sh = 1 + 499 * mx / 400
    if (model == "lit") { lx = -(1 - 2 * mx / 400); ly = -(1 - 2 * my / 300); lz = 1 }
    else { lx = .5; ly = -.5; lz = 1 }
    l = sqrt(lx * lx + ly * ly + lz * lz); lx /= l; ly /= l; lz /= l
    for (py = 30; py < 270; py++) for (px = 80; px < 320; px++) {
      # the ray from the eye (0, 0, E) (relative to the centre) through the pixel on z = 0
      rx = px + .5 - 200; ry = py + .5 - 150; rz = -E; rl = sqrt(rx * rx + ry * ry + rz * rz)
      rx /= rl; ry /= rl; rz /= rl
      b = E * rz; c = E * E - 10000; disc = b * b - c   # |o + t r|^2 = 100^2, o = (0, 0, E)
      if (disc <= 0) continue
      k = -b - sqrt(disc)
      X = k * rx; Y = k * ry; Z = E + k * rz
      nx = X / 100; ny = Y / 100; nz = Z / 100
      vx = -rx; vy = -ry; vz = -rz
      if (model == "lit") {
        red = 255 * (nx * lx + ny * ly + nz * lz)
      } else {
        hx = lx + vx; hy = ly + vy; hz = lz + vz; hl = sqrt(hx * hx + hy * hy + hz * hz)
        d = (nx * hx + ny * hy + nz * hz) / hl
        red = d > 0 ? 255 * exp(sh * log(d)) : 0
      }
      if (red >= t) { n++; sx += px; sy += py }
    }
    if (n) printf "%d %.2f %.2f\n", n, sx / n, sy / n; else print "0 0 0" }'
}
