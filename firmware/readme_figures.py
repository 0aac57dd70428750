#!/usr/bin/env python3
"""The README's "Cost on the chip" tables against what `firmware/run` measured.

Usage: firmware/run | tee LOG; firmware/readme_figures.py LOG README.md
       firmware/readme_figures.py --write LOG README.md   (rewrites every cell from the run)

Every cell of the two tables must agree with the run: code sizes exactly (llvm-size is
deterministic), instruction counts within COUNT_TOLERANCE. The counts are averages over 60
LEDs timed by SysTick at the core clock (16 MHz on the M0, 25 MHz on the M4F, against QEMU's
1 instruction per ns), so one tick is 62.5 or 40 instructions and a per-LED figure moves by a
few instructions between runs (765 and 770 on the M4F, the bind figure by a tick); 1 % covers
that and still catches any change of the code that a reader of the table would care about.
So the table cannot drift from the firmware: CI runs this after `firmware/run`.
"""
import re
import sys

COUNT_TOLERANCE = 0.01
CHIPS = ["thumbv6m-none-eabi", "thumbv7em-none-eabihf", "riscv32imc-unknown-none-elf"]

# README row label -> the cost line's text after "instructions ..." (one per chip, in order).
COST_ROWS = {
    "**fixed point** (`phong::fixed`)": "per shaded LED (the same in fixed point)",
    "fixed point, the LEDs facing the light": "per shaded LED (fixed point, facing the light)",
    "fixed point, the LEDs facing away": "per shaded LED (fixed point, facing away)",
    "fixed point, facing, with the output step": "per shaded LED (fixed point, facing the light, with the output step)",
    "f32, the default (`FastPow`, `ExactSqrt`), `scene.shade`": "per shaded LED (one point light, diffuse + specular, f32)",
    "f32, the default, the LEDs facing the light": "per shaded LED (f32, facing the light)",
    "f32, the default, the LEDs facing away": "per shaded LED (f32, facing away)",
    "f32, the default, bound once (`Shader`)": "per shaded LED with FastPow (Shader)",
    "f32, the reference grade (`Exact`, `ExactSqrt`)": "per shaded LED with the reference grade (Shader)",
    "f32, `Exact`": "per shaded LED with Exact (Shader)",
    "f32, `IntegerPower`": "per shaded LED with IntegerPower (Shader)",
    "f32, `Table<256>`": "per shaded LED with Table<256> (Shader)",
    "f32, `Schlick`": "per shaded LED with Schlick (Shader)",
    "f32, `Powf`": "per shaded LED with Powf (Shader)",
    "f32, `DiffuseSpecular` fixed set": "per shaded LED with DiffuseSpecular (fixed set) (Shader)",
    "f32, `Reciprocal`": "per shaded LED with Reciprocal (Shader)",
    "f32, `FastInvSqrt`": "per shaded LED with FastInvSqrt (Shader)",
    "f64": "per shaded LED (the same in f64)",
    "fixed point, the ring's own scene (two lights, attenuation, ambient, output step)": "per shaded LED (the ring: two lights, attenuation, ambient, output step; fixed point)",
    "fixed point, the ring, its point light an OpenGL spot light (exponent 8, cutoff 60°)": "per shaded LED (the ring, its point light an OpenGL spot light; fixed point)",
    "fixed point, the ring, its point light a smooth spot light (inner 0.5, outer 1 rad)": "per shaded LED (the ring, its point light a smooth spot light; fixed point)",
    "f32, the ring's own scene, bound once (no output step)": "per shaded LED (the ring: two lights, attenuation, ambient; f32, Shader)",
    "f32, the ring, its point light an OpenGL spot light": "per shaded LED (the ring, its point light an OpenGL spot light; f32, Shader)",
    "f32, the ring, its point light a smooth spot light": "per shaded LED (the ring, its point light a smooth spot light; f32, Shader)",
    "fixed point: binding the shader (once per frame, floating point)": "to bind the fixed-point shader (once per frame)",
}
SIZE_ROWS = {
    "f32, ambient only (`AmbientOnly`)": "ambient-only",
    "f32, diffuse only (`DiffuseOnly`)": "diffuse-only",
    "f32, the lecture's terms (`Terms<true, true, true, true>`: ambient, diffuse, specular, attenuation)": "lecture",
    "f32, every term but spot lights' cones (`Terms<true, true, true, true, true>`)": "no-cones",
    "f32, every term (`Full`)": "full",
    "fixed point, ambient only": "fixed-ambient-only",
    "fixed point, diffuse only": "fixed-diffuse-only",
    "fixed point, the lecture's terms": "fixed-lecture",
    "fixed point, every term but spot lights' cones": "fixed-no-cones",
    "fixed point, every term": "fixed-full",
}


def number(cell):
    return float(cell.replace("*", "").replace(" ", "").replace("\u202f", ""))


def figure(n):
    """A cell as the README writes it: whole numbers, thousands separated by a space."""
    return f"{round(n):,}".replace(",", " ")


def run_figures(log):
    """The run's figures: {(chip, cost line): count}, {(chip, probe): shading path bytes}."""
    costs, sizes, chip = {}, {}, None
    for line in log:
        m = re.match(r"== (\S+) on qemu", line)
        if m:
            chip = m.group(1)
        m = re.match(r"cost: ([\d.]+) instructions (.*?)(?: \[\d+ LEDs\])?$", line)
        if m and chip:
            costs[(chip, m.group(2))] = float(m.group(1))
        m = re.match(r"size: (\S+) (\S+): text \d+ B, shading path (\d+) B", line)
        if m:
            sizes[(m.group(1), m.group(2))] = int(m.group(3))
    return costs, sizes


def table_row(line):
    """The cells of a chip-table row (label and three chips), or None for any other line."""
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 4 and (cells[0] in COST_ROWS or cells[0] in SIZE_ROWS):
        return cells
    return None


def write(log_path, readme_path):
    """Rewrites every cell of the two tables from the run (missing figures are an error)."""
    costs, sizes = run_figures(open(log_path, encoding="utf-8").read().splitlines())
    out = []
    for line in open(readme_path, encoding="utf-8").read().splitlines():
        cells = table_row(line)
        if cells:
            key, table = (COST_ROWS, costs) if cells[0] in COST_ROWS else (SIZE_ROWS, sizes)
            values = [table[(chip, key[cells[0]])] for chip in CHIPS]
            line = "| " + cells[0] + " | " + " | ".join(figure(v) for v in values) + " |"
        out.append(line)
    open(readme_path, "w", encoding="utf-8").write("\n".join(out) + "\n")


def main(log_path, readme_path):
    log = open(log_path, encoding="utf-8").read().splitlines()
    readme = open(readme_path, encoding="utf-8").read().splitlines()
    costs, sizes = run_figures(log)
    rows = {}
    for line in readme:
        cells = table_row(line)
        if cells:
            rows[cells[0]] = cells[1:]
    errors, checked = [], 0
    # (row labels → what the run calls them, measured values, whether a cell agrees, unit)
    tables = [
        (COST_ROWS, costs, lambda doc, run: abs(doc - run) <= COUNT_TOLERANCE * run, ""),
        (SIZE_ROWS, sizes, lambda doc, run: doc == run, " B"),
    ]
    for labels, measured, agrees, unit in tables:
        for label, key in labels.items():
            for chip, cell in zip(CHIPS, rows.get(label, [])):
                run = measured.get((chip, key))
                if run is None:
                    errors.append(f"{chip}: the run has no figure '{key}'")
                    continue
                checked += 1
                if not agrees(number(cell), run):
                    errors.append(f"{label} on {chip}: README says {cell}{unit}, the run measured {run}{unit}")
    missing = [l for l in list(COST_ROWS) + list(SIZE_ROWS) if l not in rows]
    errors += [f"README has no row '{l}'" for l in missing]
    for e in errors:
        print(f"firmware/readme_figures: {e}", file=sys.stderr)
    if errors:
        sys.exit(1)
    print(f"firmware/readme_figures: all {checked} cells of the README's chip tables agree with the run")


if __name__ == "__main__":
    if sys.argv[1] == "--write":
        write(sys.argv[2], sys.argv[3])
    main(sys.argv[-2], sys.argv[-1])
