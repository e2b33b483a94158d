#!/bin/bash
# Scene numbers at the edges of their documented ranges (docs/scene-format.md) render finite
# images that show the surface, with every kind of technique and on --device host; direction
# vectors of any finite size give the image of their unit vector. Issue 17 item 7: depth_scale
# 1e36 and uv_tiling 1e37 gave NaN on every hit, camera.up [1e20, 1e20, 1e20] one constant colour.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

# The frozen default scene with small maps: the same view as assets/scenes/default.json, at a
# fraction of its texture loading (35 renders).
SCENE=$SRC/tests/data/reference/default_scene.json
SMALL=(--set camera.width=48 --set camera.height=36 -q)

# stat_counts FILE CHANNELS WHAT: the per-channel NanCount or InfCount line, zeros squeezed out.
stat_counts()
{
    oiiotool "$1" --ch "$2" --printstats | sed -n "s/.*$3: //p" | tr -d ' 0'
}

# expect_finite_surface LABEL FILE [finite-only]: no NaN or Inf in R,G,B,A and, unless
# finite-only, at least one hit (finite Z).
expect_finite_surface()
{
    [ -z "$(stat_counts "$2" R,G,B,A NanCount)" ] || fail "$1: NaN in R,G,B,A"
    [ -z "$(stat_counts "$2" R,G,B,A InfCount)" ] || fail "$1: Inf in R,G,B,A"
    [ "${3:-}" != finite-only ] || return 0
    local misses size
    misses=$(oiiotool "$2" --ch Z --printstats | sed -n 's/.*InfCount: *//p')
    size=$(oiiotool --info "$2" | sed -n 's/.*: *\([0-9]*\) x *\([0-9]*\),.*/\1*\2/p')
    [ -n "$misses" ] && [ -n "$size" ] && [ "$misses" -lt $((size)) ] || fail "$1: no pixel hits the surface"
}

corners=(
    "deepest relief|material.depth_scale=1e6"
    "finest tiling|surface.uv_tiling=[1e6,1e6]"
    "largest scene|surface.size=[1e6,1e6]|camera.position=[0,1e6,1e6]|material.depth_scale=1e6"
    "smallest scene|surface.size=[1e-6,1e-6]|camera.position=[0,1.5e-6,2.6e-6]|material.depth_scale=5e-8"
    "narrowest fov|camera.fov_y=0.01"
    # 179.99 degrees maps the centre pixel to 89.8 degrees off the axis on an even width; an odd
    # frame has a pixel on the axis, and that one looks straight down at the quad.
    "widest fov|camera.fov_y=179.99|camera.position=[0,0.5,0.001]|camera.up=[0,0,-1]|camera.width=49|camera.height=37"
    "brightest point light|light.type=point|light.position=[1e6,1e6,1e6]|light.intensity=1e6|light.color=[1e6,1e6,1e6]|material.specular=1e6|material.shininess=1e6|light.ambient=1e6|background=[1e6,1e6,1e6]"
    "extreme directions|light.direction=[1e38,-1e38,1e-45]|surface.normal=[1e-44,1e38,0]|surface.tangent=[3e38,0,1e-40]"
)
for corner in "${corners[@]}"; do
    IFS='|' read -r -a parts <<<"$corner"
    label=${parts[0]}
    sets=()
    for s in "${parts[@]:1}"; do sets+=(--set "$s"); done
    # every corner through pom (the packet march), exact and tessellation; the parallax formula
    # and the host renderer on the four corners of size and depth, where they differ most
    techniques=(pom exact tessellation)
    core=0
    case $label in "deepest relief" | "finest tiling" | "largest scene" | "smallest scene") core=1 ;; esac
    [ "$core" -eq 1 ] && techniques+=(parallax)
    for t in "${techniques[@]}"; do
        check "$label, $t: finite pixels, surface visible"
        run "$HFR" render "$SCENE" "${SMALL[@]}" "${sets[@]}" --technique "$t" --exr c.exr
        expect_rc 0
        # A million-deep relief under a 2x2 quad lies out of this camera's view once it is a
        # bounded mesh; the marchers see the tiled relief through the quad (silhouettes off).
        if [ "$t" = tessellation ] && [ "$label" = "deepest relief" ]; then
            expect_finite_surface "$label ($t)" c.exr finite-only
        else
            expect_finite_surface "$label ($t)" c.exr
        fi
    done
    [ "$core" -eq 1 ] || continue
    check "$label, relief on --device host: finite pixels, surface visible"
    run "$HFR" render "$SCENE" "${SMALL[@]}" "${sets[@]}" --technique relief --device host --exr c.exr
    expect_rc 0
    expect_finite_surface "$label (host)" c.exr
done

check "camera.up of any finite length renders as its unit vector ([1e20,1e20,1e20], [1e-40,1e-40,1e-40] = [1,1,1])"
run "$HFR" render "$SCENE" "${SMALL[@]}" --set 'camera.up=[1,1,1]' --exr up_unit.exr
expect_rc 0
for up in '[1e20,1e20,1e20]' '[1e-40,1e-40,1e-40]'; do
    run "$HFR" render "$SCENE" "${SMALL[@]}" --set "camera.up=$up" --exr up_other.exr
    expect_rc 0
    idiff -q -fail 0 up_unit.exr up_other.exr >/dev/null || fail "camera.up=$up differs from [1,1,1]"
done

echo "cli_float_ranges: all checks passed"
