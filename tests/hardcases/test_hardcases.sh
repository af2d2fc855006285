#!/usr/bin/env bash
# Bad-input scenes rendered headless (hard_scene): each one must exit 0, give the documented
# fallback picture (byte-identical to the same scene written with the fallback value), print
# its message exactly once over a multi-frame run, and still draw the object where it should
# be drawn (PNG bytes cannot be NaN: a NaN-poisoned object would vanish or go flat).
# Usage: test_hardcases.sh BIN_DIR
set -u
bin=$(cd "$1" && pwd)
exe="$bin/hard_scene"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
unset DISPLAY WAYLAND_DISPLAY

passes=0; fails=0; known=0
ok()  { passes=$((passes+1)); echo "ok   - $1"; }
bad() { fails=$((fails+1)); echo "FAIL - $1"; }
check() { if eval "$2"; then ok "$1"; else bad "$1"; fi; }
# A documented expectation the runtime does not meet yet: reported, not counted as a failure.
known_fail() { if eval "$2"; then ok "$1 (was a known failure: now passes)"; else known=$((known+1)); echo "KNOWN-FAIL: $1 ($3)"; fi; }

# ---- render everything first, two at a time (2 cores) ---------------------------------------
# run NAME FRAMES KEY|- [HARD_SETUP] [extra flags...] -> NAME.png, NAME.err, NAME.rc
run() {
  local name=$1 frames=$2 k=$3 setup=${4:-}; shift 4 2>/dev/null || shift $#
  local ev=/dev/null
  if [ "$k" != - ]; then echo "1 key $k" > "$name.events"; ev=$name.events; fi
  ( HARD_SETUP=$setup "$exe" --headless --frames "$frames" --events "$ev" --out "$name.png" "$@" \
      2>"$name.err" >/dev/null; echo $? > "$name.rc" ) &
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
}
# The three 720x720 spheres (~1M triangles, ~1-2 s a frame on llvmpipe) go first, 2 frames.
run size_big 2 - size_huge  # 7400x7400: ~8 s, 1.4 GB
run det10000 2 f
run detmax   2 g
run det720   2 h
run default 5 -
run bg      5 z
for k in a b c d e; do run det_$k 5 $k; done
run rad0 5 i;  run radnan 5 j;  run radneg 5 k
run scale0 5 l; run scaleflat 5 m
run dirzero 5 n
run light9 5 p; run light8 5 q
run falloff0 5 r; run falloff1 5 s
run fillneg 5 t; run fill0 5 u; run fill300 5 v; run fill255 5 w; run fillnan 5 x
run fill300int 5 _; run fillnegint 5 :
run shine0 5 y; run shine1 5 A; run shineneg 5 B
run shinemouse 5 C "" --mouse -500,0
run popmatrix 5 D
run model99 5 E; run modelphong 5 F
run rough0 5 G; run rough03 5 H; run roughnan 5 I
run ctl_dirlight 5 o; run ctl_rough 5 J; run ctl_model 5 K
run radhuge 3 L; run radmax 3 T; run rad1e6 3 M; run inside 3 P; run inside2 3 U
run far_x 3 N; run far_z 3 O; run far_dot 3 Q; run behind 3 R
run mirror_x 3 S; run mirror_xy 3 V; run mirror_xyz 3 W; run rot_pi 3 X
run translate_nan 3 Y; run scale_inf 3 Z; run rotate_nan 3 6
run camera_eye 3 1; run camera_up 3 2; run persp_fov0 3 3; run persp_far 3 4; run ortho_empty 3 5
run star5000 2 7
run light_nan 5 8; run ambient_nan 5 9; run ambient_none 5 0
run translate_overflow 3 '!'; run shape_unended 5 '@'
run cm_max0 5 .; run ell_neg 5 ,; run ell_pos 5 /; run rect_nan 5 '~'; run rect_rneg 5 %; run rect_sq 5 '&'
run arc_far 3 '('; run noise_oct 3 ')'; run bez_neg 3 +; run bez_1 3 =
run size_twice 5 - size_twice
run size_zero  5 - size_zero
run size_100   5 - size_100
wait

# ---- helpers ---------------------------------------------------------------------------------
exits0()  { [ "$(cat "$1.rc" 2>/dev/null)" = 0 ] && [ -s "$1.png" ]; }
same()    { exits0 "$1" && exits0 "$2" && cmp -s "$1.png" "$2.png"; }
differs() { exits0 "$1" && exits0 "$2" && ! cmp -s "$1.png" "$2.png"; }
# the same picture up to one level per channel (two drawing paths: the CPU frames and GL's
# mesh path round the last bit of an interpolation either way; tests/raycast bounds it)
near()    { exits0 "$1" && exits0 "$2" && [ "$(compare -metric PAE "$1.png" "$2.png" null: 2>&1 | sed 's/ .*//')" -le 257 ]; }
# exactly one stderr line containing the (fixed) text
once()    { [ "$(grep -cF -- "$2" "$1.err")" -eq 1 ]; }
# stderr holds nothing but the "wrote NAME.png" notice
quiet()   { [ -z "$(grep -vF "hard_scene: wrote $1.png" "$1.err")" ]; }
# the pixel at (x, y) as ImageMagick writes it, e.g. srgb(199,120,80)
px()      { convert "$1.png" -format "%[pixel:p{$2,$3}]" info: 2>/dev/null; }
# how many pixels differ between two pictures
ndiff()   { compare -metric AE "$1.png" "$2.png" null: 2>&1; }
dims()    { od -An -tu1 -j16 -N8 "$1.png" | tr -s ' '; }

# ---- the cases -------------------------------------------------------------------------------
check "default scene renders, exit 0, silent" 'exits0 default && quiet default && differs default bg'

# sphereDetail(0), (1), (2), (-7) == sphereDetail(3, 2), silently (PGraphics clamps silently)
for k in a b c d; do
  v=$(case $k in a) echo 0;; b) echo 1;; c) echo 2;; d) echo -7;; esac)
  check "sphereDetail($v) == sphereDetail(3, 2), exit 0, no message" 'same det_$k det_e && quiet det_$k'
done
check "sphereDetail(3, 2) draws something (not background)" 'differs det_e bg'

# sphereDetail(10000) and INT_MAX == 720, one message each
check "sphereDetail(10000) == sphereDetail(720)" 'same det10000 det720'
check "sphereDetail(10000): one message" 'once det10000 "sphereDetail(10000, 10000): more than 720 gives no new angles; using 720, 720"'
check "sphereDetail(INT_MAX) == sphereDetail(720)" 'same detmax det720'
check "sphereDetail(INT_MAX): one message" 'once detmax "sphereDetail(2147483647, 2147483647): more than 720 gives no new angles; using 720, 720"'
check "sphereDetail(720): no message, sphere drawn" 'quiet det720 && differs det720 bg'

# sphere radius
check "sphere(0) == background only, no message" 'same rad0 bg && quiet rad0'
check "sphere(NAN) == background only" 'same radnan bg'
check "sphere(NAN): one message" 'once radnan "sphere(nan): the radius must be a finite number; not drawn"'
# (The mirrored sphere is not culled, so it takes GL's mesh path; sphere(50) the CPU's.)
check "sphere(-50) == sphere(50) within a level (lit side stays outside), no message" 'near radneg default && quiet radneg'

# scale
check "scale(0) == background only" 'same scale0 bg'
check "scale(1, 1, 0) draws a flat disc (not background, not the sphere)" 'exits0 scaleflat && differs scaleflat bg && differs scaleflat default'

# lights
check "directionalLight direction (0,0,0) == scene without that light" 'same dirzero default'
check "directionalLight (0,0,0): one message" 'once dirzero "directionalLight(): the direction (0.000000, 0.000000, 0.000000) has no length; this light gives no diffuse or specular light"'
check "9th pointLight == 8 lights" 'same light9 light8 && differs light8 bg'
check "9th pointLight: one message" 'once light9 "pointLight(): can only create 8 lights; this one and any further lights in this frame are ignored"'
check "8 lights: no message" 'quiet light8'
check "lightFalloff(0,0,0) == lightFalloff(1,0,0)" 'same falloff0 falloff1 && differs falloff1 bg'
check "lightFalloff(0,0,0): one message" 'once falloff0 "lightFalloff(0.000000, 0.000000, 0.000000): the coefficients must be >= 0 and not all 0; using (1, 0, 0)"'

# fill (PGraphics.colorCalc(float) clamps silently; NaN -> 0 with one message)
check "fill(-50.0) == fill(0)" 'same fillneg fill0 && quiet fillneg'
check "fill(300.0) == fill(255)" 'same fill300 fill255 && quiet fill300'
check "fill(NAN) == fill(0), one message" 'same fillnan fill0 && once fillnan "fill(nan): colour values must be numbers; NaN counts as 0"'
# fill(int): colorCalc(int)'s rule. 300 has no alpha bits and is above 255: the packed colour
# 0x0000012C, alpha 0 (nothing drawn, one message); -50 is 0xFFFFFFCE, an opaque colour.
check "fill(300) (an int): nothing drawn, one message" 'same fill300int bg && once fill300int "fill(300): a whole number above the colorMode() maximum (255) is a packed colour 0x0000012C with alpha 0"'
check "fill(-50) (an int): the packed colour 0xFFFFFFCE, drawn" 'differs fillnegint bg && ! same fillnegint fill0 && quiet fillnegint'
check "fill(0) sphere is drawn (black on grey, not background)" 'differs fill0 bg'

# shininess
check "shininess(0) renders, differs from shininess(1) and from background" 'exits0 shine0 && differs shine0 shine1 && differs shine0 bg && quiet shine0'
check "shininess(-5) == shininess(0)" 'same shineneg shine0'
check "shininess(-5): one message" 'once shineneg "shininess(-5.000000): shininess must be 0..1000000; using 0.000000"'
check "shininess(map(mouseX)) with --mouse -500,0 == shininess(0)" 'same shinemouse shine0'
check "shininess(map(mouseX)) negative: one message" 'once shinemouse "shininess(-125.000000): shininess must be 0..1000000; using 0.000000" && [ "$(grep -c "shininess" shinemouse.err)" -eq 1 ]'

# popMatrix without pushMatrix, every frame
check "popMatrix() without push == without it" 'same popmatrix default'
check "popMatrix() without push: one message over 5 frames" 'once popmatrix "popMatrix(): missing a pushMatrix() to go with it; ignored"'

# huge radii, far and behind-camera spheres, the eye inside a sphere. The default camera of
# this 200x150 sketch sits at z = 75 / tan(30 deg) = 129.9, near 12.99, far 1299.
check "sphere(1e30): the eye is inside, the far wall is past the far plane: background, silent" 'same radhuge bg && quiet radhuge'
check "sphere(3.4e38) (near FLT_MAX): background, silent" 'same radmax bg && quiet radmax'
check "sphere(1e6): background, silent" 'same rad1e6 bg && quiet rad1e6'
# Seen from inside, the wall faces the eye as back faces, lit with -N = toward the eye: the
# centre pixel is fill * (ambient 0.5 + diffuse 0.5) = 200*0.5 + 200*0.5 -> 199 (float), as the
# sphere's front at the centre.
check "sphere(1000) around the eye covers every pixel" '[ "$(ndiff inside bg)" = 30000 ] && quiet inside'
check "sphere(1000) around the eye: the centre pixel is the hand value (199,120,80)" '[ "$(px inside 100 75)" = "srgb(199,120,80)" ]'
check "sphere(200) around the eye, off centre: covers every pixel" '[ "$(ndiff inside2 bg)" = 30000 ] && [ "$(px inside2 100 75)" = "srgb(199,120,80)" ]'
check "translate(1e7, 0, 0): off screen, background, silent" 'same far_x bg && quiet far_x'
check "translate(0, 0, -1e6): past the far plane, background" 'same far_z bg && quiet far_z'
# at distance 929.9 a radius of 50 projects to 50 * 129.9 / 929.9 = 6.98 px: ~153 pixels
check "translate(0, 0, -800): a dot of ~153 pixels (120..190)" 'n=$(ndiff far_dot bg); [ "$n" -ge 120 ] && [ "$n" -le 190 ]'
check "a sphere behind the camera: background, silent" 'same behind bg && quiet behind'
# negative scale: P3D picks the side by screen winding, so a mirrored sphere's outside is lit
# as a back face (with -N): no diffuse from lights()'s light toward -z, ambient only:
# 200 * 0.5 = 100 -> (100, 60, 40). Two flips are a rotation: the same picture.
check "scale(-1, 1, 1): outside lit as a back face, centre = (100,60,40)" '[ "$(px mirror_x 100 75)" = "srgb(100,60,40)" ] && differs mirror_x bg && quiet mirror_x'
check "scale(-1): the same, centre = (100,60,40)" '[ "$(px mirror_xyz 100 75)" = "srgb(100,60,40)" ] && quiet mirror_xyz'
check "scale(-1, -1, 1) == rotateZ(PI) == the unscaled sphere" 'same mirror_xy rot_pi && same rot_pi default && quiet mirror_xy'
check "default sphere: centre = (199,120,80) (hand value)" '[ "$(px default 100 75)" = "srgb(199,120,80)" ]'

# NaN/Inf transforms and degenerate cameras/projections are ignored, with one message
check "translate(NAN) ignored == default" 'same translate_nan default'
check "translate(NAN): one message" 'once translate_nan "translate(nan, 0.000000, 0.000000): the values must be finite numbers; ignored"'
check "scale(INFINITY) ignored == default" 'same scale_inf default'
check "scale(INFINITY): one message" 'once scale_inf "scale(inf, inf, inf): the values must be finite numbers; ignored"'
check "rotate(NAN) ignored == default, one message" 'same rotate_nan default && once rotate_nan "rotateZ(nan): the values must be finite numbers; ignored"'
check "camera() with eye == centre ignored == default, one message" 'same camera_eye default && once camera_eye "camera(): the eye and the centre are the same point (0.000000, 0.000000, 0.000000); ignored"'
check "camera() with up along the view ignored == default, one message" 'same camera_up default && once camera_up "camera(): the up vector (0.000000, 0.000000, 1.000000) has no length or is parallel to the view direction; ignored"'
check "perspective(0, ...) ignored == default, one message" 'same persp_fov0 default && once persp_fov0 "perspective(0.000000, 1.333333, 10.000000, 1000.000000): needs 0 < fovy < PI, aspect > 0 and 0 < near < far; ignored"'
check "perspective() with far < near ignored == default, one message" 'same persp_far default && once persp_far "): needs 0 < fovy < PI"'
check "ortho(0, 0, 0, 0) ignored == default, one message" 'same ortho_empty default && once ortho_empty "ortho(0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 1299.038086): left/right, bottom/top and near/far must differ; ignored"'

# size
check "size() twice: the first wins (200x150, same picture)" 'same size_twice default && [ "$(dims size_twice)" = " 0 0 0 200 0 0 0 150" ]'
check "size() twice: one message" 'once size_twice "size(300, 300) ignored: the sketch is already 200x150 (call size() once, first thing in setup())"'
check "size(0, 0) == size(100, 100)" 'same size_zero size_100 && [ "$(dims size_zero)" = " 0 0 0 100 0 0 0 100" ]'
check "size(0, 0): one message" 'once size_zero "size(0, 0): width and height must be 1..16384; using 100x100"'

# 7400^2 * (2 samples * 8 + 4) bytes = 1044 MB > the 1 GB buffer budget: single-sampled
check "size(7400, 7400): drawn single-sampled at full size, exit 0" 'exits0 size_big && [ "$(dims size_big)" = " 0 0 28 232 0 0 28 232" ]'
check "size(7400, 7400): one message" 'once size_big "size(7400, 7400): multisampling would need at least 1044 MB of buffers; drawing without it (as noSmooth())"'

# shading extensions
check "specularModel(99) keeps the current model" 'same model99 modelphong && differs modelphong bg'
check "specularModel(99): one message" 'once model99 "specularModel(99): unknown model; keeping the current one"'
check "roughness(0) == roughness(0.3)" 'same rough0 rough03 && differs rough03 bg'
check "roughness(0): one message" 'once rough0 "roughness(0.000000): the value must be a positive number; using 0.300000"'
check "roughness(NAN) == roughness(0.3)" 'same roughnan rough03'
check "roughness(NAN): one message" 'once roughnan "roughness(nan): the value must be a positive number; using 0.300000"'
check "roughness(0.3): no message" 'quiet rough03'

# controls: a real red light, another roughness, the default model each change the picture
check "control: a red directionalLight with a direction changes the picture" 'differs ctl_dirlight default'
check "control: roughness(0.05) differs from roughness(0.3)" 'differs ctl_rough rough03'
check "control: PHONG_SPECULAR differs from PROCESSING_SPECULAR" 'differs ctl_model modelphong'

# issue 21: a concave polygon past 4,096 vertices, lights and transforms past the float
# range, a shape never ended. The star of 2,500 points (radii 60, 20) has the area of its
# 5,000 triangles from the centre: 2500 * 60 * 20 * sin(pi / 2500) = 3769.9 pixels. White on
# black, the picture's mean times its 30,000 pixels is the area covered (2x MSAA edges count
# by their share); a fan over it covers the convex hull, about pi * 60^2 = 11,310.
cover=$(convert star5000.png -colorspace gray -format "%[fx:mean*w*h]" info: 2>/dev/null)
check "a 5,000-vertex concave star covers its area (3769.9 px within 5%; got $cover), silently" 'exits0 star5000 && awk -v c="$cover" "BEGIN { exit !(c > 3581 && c < 3958) }" && quiet star5000'
check "pointLight(NAN position) and spotLight(INFINITY angle) ignored == lights() alone" 'same light_nan default'
check "pointLight/spotLight non-finite: one message each" 'once light_nan "pointLight(255.000000, 255.000000, 255.000000, nan, 0.000000, 100.000000): the values must be finite numbers; ignored" && once light_nan "spotLight(255.000000, 0.000000, 0.000000, 0.000000, 0.000000, 100.000000, 0.000000, 0.000000, -1.000000, inf, 2.000000): the values must be finite numbers; ignored"'
check "ambientLight(NAN, ...) ignored == the scene without it, one message" 'same ambient_nan ambient_none && once ambient_nan "ambientLight(nan, 100.000000, 100.000000, 0.000000, 0.000000, 0.000000): the values must be finite numbers; ignored"'
check "translate(3e38) twice: the second overflows, ignored with one message; the third brings the sphere back" 'same translate_overflow default && once translate_overflow "): the transformation overflows the float range; ignored"'
check "beginShape() never ended: one message over 5 frames, the rest drawn" 'same shape_unended default && once shape_unended "beginShape(): no endShape() before the end of the frame; the shape is not drawn"'

# issue 18: 2D primitives, colorMode, noise, curves
check "colorMode(RGB, 0) is ignored: the default picture, one message" 'same cm_max0 default && once cm_max0 "colorMode(RGB, 0, 0, 0, 0): every maximum must be a positive number; ignored"'
check "ellipse with negative sizes == the positive ellipse, silent" 'same ell_neg ell_pos && differs ell_pos bg && quiet ell_neg'
check "rect(NAN, ...): background, one message" 'same rect_nan bg && once rect_nan "rect(nan, 0, 50, 50): the values must be finite numbers; not drawn"'
check "rect with a negative corner radius == square corners, one message" 'same rect_rneg rect_sq && differs rect_sq bg && once rect_rneg "corner radii must be 0 or more"'
check "arc from -1e30: drawn, exit 0, silent" 'exits0 arc_far && differs arc_far bg && quiet arc_far'
check "noiseDetail(2^30): 64 octaves, one message" 'exits0 noise_oct && once noise_oct "noiseDetail(1073741824): more than 64 octaves add nothing a float can hold; using 64"'
check "bezierDetail(-5) == bezierDetail(1), one message" 'same bez_neg bez_1 && once bez_neg "bezierDetail(-5): the detail must be 1..10000; using 1"'

# no run may leave an error behind: every run exited 0
allzero=1
for f in *.rc; do [ "$(cat "$f")" = 0 ] || { allzero=0; echo "# ${f%.rc} exited $(cat "$f"): $(head -c 400 "${f%.rc}.err")"; }; done
check "every run exits 0" '[ $allzero -eq 1 ]'

[ $known -gt 0 ] && echo "# $known known failure(s), not counted"
echo "hardcases: $passes passed, $fails failed"
[ $fails -eq 0 ]
