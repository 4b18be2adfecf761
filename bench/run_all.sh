#!/usr/bin/env bash
# Runs every benchmark and writes its tables and figures under bench/results/.
# Benchmarks are programs, not tests: run them on a quiet machine (~45 min on 2 cores).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install_deps.sh" --with-blender
dpkg-query -W -f='${Status}' libnanoflann-dev 2>/dev/null | grep -q "install ok installed" || \
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends libnanoflann-dev >&2
"$root/tools/build.sh" >/dev/null
results="$root/bench/results"
mkdir -p "$results"
bin="$root/build/bin"
{
  echo "# Ray throughput: Lantern path (full render) vs raw Embree rtcIntersect1/rtcOccluded1 on Lantern's own rays"
  echo
  echo "Best of three runs each, all cores. The raw side replays the exact rays a Lantern render of the same image traced (recorded on one thread, up to 20M). Lantern's rays per second are the render's rays over its render seconds; the seen-emission edge probe's rays (4 a pixel, traced before the render clock starts) are not counted. The last column, for reference, traces the same rays with rtcIntersect8 / rtcOccluded8, eight consecutive rays of a kind a packet: about the traversal cost of a renderer that traced eight paths abreast, these rays standing in for neighbouring paths' rays of one depth, whose coherence may differ (Lantern / that in brackets)."
  echo
  echo "| scene | size | Lantern Mrays/s | raw Embree Mrays/s | Lantern / raw | ray mix | raw Embree, 8-ray packets, Mrays/s |"
  echo "|---|---|---|---|---|---|---|"
  for s in cornell-box cornell-glass rooms-10x10; do "$bin/ray_throughput" "$root/scenes/$s.gltf" --spp 64; done
  echo
  echo "Phases: 2 render, 6 importons, 7 photons, 8 build, 9 light-id photons."
  echo
  "$bin/cancel_latency" "$root/scenes/cornell-glass.gltf" 20
  "$bin/cancel_latency" "$root/scenes/textured-floor.gltf" 20
  "$bin/cancel_latency" "$root/scenes/cornell-glass.gltf" 20 photon
  "$bin/cancel_latency" "$root/scenes/rooms-10x10.gltf" 20 photon
} > "$results/throughput.md"
# issue 2: path vs Cycles; issue 3: photon vs path vs Cycles on the photon scenes
/usr/bin/python3 "$root/bench/equal_time.py" --scenes cornell-box cornell-glass --budgets 1 2 4 8 --integrators path photon --seeds 3 4 5 \
  --name equal_time
/usr/bin/python3 "$root/bench/equal_time.py" --scenes cornell-glass indirect-caustic door-slit --budgets 2 4 8 16 --seeds 3 4 5 \
  --integrators path photon --name equal_time_photon_scenes
# issue 7: glossy and rough materials
/usr/bin/python3 "$root/bench/equal_time.py" --scenes glossy-interior --budgets 4 8 16 --seeds 3 4 5 --integrators photon path --name equal_time_glossy
/usr/bin/python3 "$root/bench/texture_filter.py"
{
  echo "# Stored photons in the regions the camera sees or gathers from"
  echo
  echo "Region: first diffuse hits of 200k camera rays and one cosine gather bounce from each (an oracle independent of the importons); inside = an oracle point within 0.25 m on the photon's side."
  echo
  echo "| scene | deposition | eps | trajectories | stored | memory | global in region | caustic in region |"
  echo "|---|---|---|---|---|---|---|---|"
  for s in rooms-10x10 door-slit; do "$bin/photon_share" "$root/scenes/$s.gltf" 1000000; done
  # the old default eps, at which the paper's power-chosen lights keep their share too
  for s in rooms-10x10 door-slit; do "$bin/photon_share" "$root/scenes/$s.gltf" 1000000 0.0001; done
} > "$results/photon_share.md"
/usr/bin/python3 "$root/bench/photon_memory.py"
/usr/bin/python3 "$root/bench/photon_scaling.py"
# issue 4: direct light from many lights; the full integrators on the many-light scenes; Figure 5
/usr/bin/python3 "$root/bench/direct_light.py" --budgets 2 4 8
/usr/bin/python3 "$root/bench/light_scaling.py"
/usr/bin/python3 "$root/bench/equal_time.py" --scenes rooms-10x10 occluded-lights shop-hall --budgets 4 8 16 --seeds 3 4 5 \
  --integrators photon path --name equal_time_many_lights
# issue 39: no photon leaks through closed single-sided fixtures; caustics of a bulb through a glass cube;
# what the eps-clamped photons add; what the side test costs (against a build of the commit before it)
/usr/bin/python3 "$root/bench/equal_time.py" --scenes glass-cube --budgets 5 20 --seeds 3 4 5 --integrators photon path \
  --name equal_time_glass_cube
/usr/bin/python3 "$root/bench/eps_photons.py"
/usr/bin/python3 "$root/bench/figure5.py" --scene occluded-lights --seconds 4
/usr/bin/python3 "$root/bench/figure5.py" --scene rooms-10x10 --seconds 4
# issue 5: the Blender add-on's export time, time to first pixels, overhead against the CLI
blender -b --factory-startup --python "$root/bench/blender_addon.py" -- --zip "$root/build/lantern-blender-addon.zip" \
  --lantern "$bin/lantern"
# issue 32: the add-on's exports in today's Blender (PyPI's bpy), and Mitsuba 3 as a second peer renderer
"$root/tools/python_envs.sh" bpy-4.2 bpy-5.0 mitsuba
for v in 4.2 5.0; do
  "$root/.venv/bpy-$v/bin/python" "$root/bench/blender_addon.py" -- --zip "$root/build/lantern-blender-addon.zip" \
    --lantern "$bin/lantern" --export-only
done
"$root/.venv/mitsuba/bin/python" "$root/bench/peers.py"
# issue 6: scale (10M triangles, 10k lights, 1e8 photons: ~6 min) and soak, 200 renders through the C API and 50 through the add-on
/usr/bin/python3 "$root/bench/scale.py"
/usr/bin/python3 "$root/bench/soak.py" 200
blender -b "$root/scenes/interior.blend" --python "$root/bench/blender_soak.py" -- --zip "$root/build/lantern-blender-addon.zip"
# issue 2: where a ray's instructions go (Embree's against Lantern's own; callgrind, ~1 min)
"$root/bench/ray_instructions.sh"
# issue 6: leaks and memory errors under valgrind (20 renders of the C API soak, ~10 min)
"$root/bench/valgrind.sh" 20
if [[ -x "$bin/kdtree_vs_nanoflann" ]]; then "$bin/kdtree_vs_nanoflann" > "$results/kdtree.md"; fi
cat "$results"/*.md
