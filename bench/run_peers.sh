#!/usr/bin/env bash
# floe's particle throughput against LAMMPS and LIGGGHTS on the same lattice.
#
#   bash bench/run_peers.sh [--build DIR] [--steps N] [--dt S] [--repeat R]
#                           [--json FILE] [--keep DIR]
#
# 1. floe_bench_throughput (granular and bonded HCP lattice, 1 and 2 threads);
# 2. the same lattices written as LAMMPS data (floe_bench_throughput
#    --write-lammps) and run, each on one core (serial, OMP_NUM_THREADS=1),
#    with LAMMPS pair_style gran/hooke/history (granular), LAMMPS
#    bond_style harmonic (bonded, central-force bonds) and LIGGGHTS
#    pair_style gran model hooke/stiffness tangential history (granular);
#    a peer that is not installed is skipped with a message;
# 3. particle-steps/s = steps x atoms / "Loop time", the ratios floe/peer
#    (floe on 1 thread against each single-core peer) and the targets.
# With --repeat R every run is made R times and the fastest is kept (the
# machine may be shared). The machine, its load and the date are printed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="$root/build"
steps=1000
dt=1e-6
repeat=1
json_out=""
keep=""

while [ $# -gt 0 ]; do
  case "$1" in
    --build)  build="$2"; shift 2 ;;
    --steps)  steps="$2"; shift 2 ;;
    --dt)     dt="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --json)   json_out="$2"; shift 2 ;;
    --keep)   keep="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "run_peers.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

bench="$build/bench/floe_bench_throughput"
if [ ! -x "$bench" ]; then
  echo "run_peers.sh: $bench not found; build it with" >&2
  echo "  cmake -S $root -B $build -DCMAKE_BUILD_TYPE=Release && cmake --build $build --target floe_bench_throughput" >&2
  exit 1
fi
command -v python3 >/dev/null || { echo "run_peers.sh: python3 is needed to parse the results" >&2; exit 1; }

if [ -n "$keep" ]; then work="$keep"; mkdir -p "$work"; else work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT; fi

echo "== machine"
echo "date:    $(date)"
echo "nproc:   $(nproc)"
echo "cpu:     $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
busy() { # per cent of all cores busy over 3 s (other work on a shared machine)
  local a b c d e f g h t1 i1 t2 i2
  read -r _ a b c d e f g h _ < /proc/stat; t1=$((a+b+c+d+e+f+g+h)); i1=$((d+e))
  sleep 3
  read -r _ a b c d e f g h _ < /proc/stat; t2=$((a+b+c+d+e+f+g+h)); i2=$((d+e))
  echo $(( 100 - 100 * (i2 - i1) / (t2 - t1) ))
}
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min); cores busy before the runs: $(busy)%"
echo "floe bench: $bench  steps $steps  dt $dt s  repeat $repeat (fastest kept)"

# --- floe ---------------------------------------------------------------
for r in $(seq 1 "$repeat"); do
  echo "== floe run $r/$repeat"
  "$bench" --steps "$steps" --dt "$dt" --threads 1,2 --json > "$work/floe.$r.json"
  python3 - "$work/floe.$r.json" <<'EOF'
import json, sys
for c in json.load(open(sys.argv[1]))["results"]:
    print(f"  {c['case']:9s} {c['threads']} thread(s): {c['particle_steps_per_s']/1e6:7.3f} M particle-steps/s"
          f"  (touching {c['touching_first_step']} -> {c['touching_last_step']}, KE_end {c['kinetic_energy_end_J']:.6g} J,"
          f" cpu/wall {c['cpu_s']/c['wall_s']:.2f})")
EOF
done

# --- peers --------------------------------------------------------------
"$bench" --steps "$steps" --dt "$dt" --write-lammps "$work" --json

run_peer() { # name exe input
  local name="$1" exe="$2" input="$3"
  if ! command -v "$exe" >/dev/null 2>&1; then
    echo "== $name: skipped ('$exe' is not installed; apt-get install $( [ "$exe" = lmp ] && echo lammps || echo liggghts ))"
    return 0
  fi
  for r in $(seq 1 "$repeat"); do
    echo "== $name run $r/$repeat"
    if ! (cd "$work" && OMP_NUM_THREADS=1 "$exe" -var dir "$work" -in "$input" \
            -log "$work/$name.$r.log" -screen none); then
      echo "  $name failed; the end of its log:"; tail -5 "$work/$name.$r.log" | sed 's/^/    /'
      rm -f "$work/$name.$r.log"
      return 0
    fi
    grep -m1 'Loop time' "$work/$name.$r.log" | sed 's/^/  /'
  done
}
run_peer lammps_granular  lmp      "$here/lammps_granular.in"
run_peer lammps_bonded    lmp      "$here/lammps_bonded.in"
run_peer liggghts_granular liggghts "$here/liggghts_granular.in"

# --- summary ------------------------------------------------------------
echo "== cores busy right after the runs: $(busy)% (anything well above 0 means other work shared the machine)"
echo "== summary (floe 1 thread / single-core peer)"
python3 - "$work" "$repeat" "$json_out" "$(nproc)" \
  "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')" "$(date)" \
  "$steps" "$dt" <<'EOF'
import json, os, re, sys
work, repeat, json_out, nproc, cpu, date, steps, dt = sys.argv[1:9]
repeat = int(repeat)

floe = {}
for r in range(1, repeat + 1):
    for c in json.load(open(f"{work}/floe.{r}.json"))["results"]:
        key = (c["case"], c["threads"])
        if key not in floe or c["particle_steps_per_s"] > floe[key]["particle_steps_per_s"]:
            floe[key] = c

loop = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
def peer(name):
    best = None
    for r in range(1, repeat + 1):
        f = f"{work}/{name}.{r}.log"
        if not os.path.exists(f):
            continue
        text = open(f).read()
        m = loop.search(text)
        if not m:
            continue
        t, procs, n, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
        # thermo rows just before the loop line: step atoms ke [contacts or ebond]
        rows = [l.split() for l in text[:m.start()].splitlines()]
        rows = [x for x in rows if len(x) == 4 and all(re.fullmatch(r"[-+0-9.eE]+", v) for v in x)]
        rate = n * atoms / t
        rec = {"loop_time_s": t, "procs": procs, "steps": n, "atoms": atoms,
               "particle_steps_per_s": rate,
               "first_row": rows[0] if rows else None, "last_row": rows[-1] if rows else None}
        if best is None or rate > best["particle_steps_per_s"]:
            best = rec
    return best

peers = {k: peer(k) for k in ("lammps_granular", "lammps_bonded", "liggghts_granular")}

def fr(c): return floe[c]["particle_steps_per_s"] if c in floe else float("nan")
g1, g2, b1, b2 = fr(("granular", 1)), fr(("granular", 2)), fr(("bonded", 1)), fr(("bonded", 2))
print(f"  floe granular : 1 thread {g1/1e6:7.3f}  2 threads {g2/1e6:7.3f} M particle-steps/s  speed-up {g2/g1:.2f}")
print(f"  floe bonded   : 1 thread {b1/1e6:7.3f}  2 threads {b2/1e6:7.3f} M particle-steps/s  speed-up {b2/b1:.2f}")
for (case, th), c in sorted(floe.items()):
    if c["cpu_s"] < 0.9 * th * c["wall_s"]:
        print(f"  WARNING: floe {case} {th} thread(s): cpu/wall = {c['cpu_s']/c['wall_s']:.2f} in its fastest run;"
              f" other work held the cores, so this figure is low")
ratios = {}
for name, fl in (("lammps_granular", g1), ("liggghts_granular", g1), ("lammps_bonded", b1)):
    p = peers[name]
    if p is None:
        print(f"  {name:17s}: not run")
        continue
    ratios[name] = fl / p["particle_steps_per_s"]
    extra = ""
    if "granular" in name and p["first_row"]:
        extra = (f"  (touching {int(float(p['first_row'][3]))//2} -> {int(float(p['last_row'][3]))//2},"
                 f" KE_end {float(p['last_row'][2]):.6g} J)")
    elif p["last_row"]:
        extra = f"  (KE_end {float(p['last_row'][2]):.6g} J)"
    print(f"  {name:17s}: {p['particle_steps_per_s']/1e6:7.3f} M particle-steps/s, floe/peer = {ratios[name]:.2f}{extra}")

def verdict(ok): return "MET" if ok else "NOT MET"
print("== targets")
t = []
if "liggghts_granular" in ratios: t.append(("granular >= 1.5x LIGGGHTS per core", ratios["liggghts_granular"], 1.5))
if "lammps_granular" in ratios:   t.append(("granular >= 1x LAMMPS per core", ratios["lammps_granular"], 1.0))
t.append(("bonded >= 2 M particle-steps/s on 2 threads (M)", b2 / 1e6, 2.0))
if "lammps_bonded" in ratios:     t.append(("bonded >= 0.5x LAMMPS bond_style harmonic, 1 core", ratios["lammps_bonded"], 0.5))
t.append(("granular: 2 threads >= 1.8x one", g2 / g1, 1.8))
t.append(("bonded: 2 threads >= 1.8x one", b2 / b1, 1.8))
for label, value, goal in t:
    print(f"  {label:52s} {value:6.2f}  {verdict(value >= goal)}")

if json_out:
    json.dump({"date": date, "nproc": int(nproc), "cpu": cpu, "steps": int(steps), "dt_s": float(dt),
               "repeat": repeat,
               "floe": {f"{k[0]}_{k[1]}t": v for k, v in floe.items()},
               "peers": peers, "ratios_floe_1thread_over_peer": ratios,
               "targets": [{"target": l, "value": v, "goal": g, "met": v >= g} for l, v, g in t]},
              open(json_out, "w"), indent=1)
    print(f"  wrote {json_out}")
EOF
