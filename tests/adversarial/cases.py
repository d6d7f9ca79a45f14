"""The cases of the adversarial suite (run_suite.py): a command, the exit code it must end with,
a pattern its output must hold, the files it may leave (globs relative to its scratch folder),
and what to set up first. $MM is the mmbench binary, $SRC the source tree, $PLUG the folder of
the tests' plug-ins, $PY Debian's python3 (with the built module on its path); each case runs in
a scratch folder of its own, beside victim/precious.txt, which no case may touch.

Exit codes: 0 ok, 1 failure, 2 bad input (a clear message naming the file, key or option),
3 a run that stopped (diverged, or its controller failed), 128+N killed by signal N."""

from typing import NamedTuple, Tuple


class Case(NamedTuple):
    name: str
    cmd: str
    code: object  # an exit code, or a tuple of those accepted
    pattern: str = ""  # a regular expression the output must hold
    leaves: Tuple[str, ...] = ()  # globs of what the case may create, change or remove
    setup: str = ""
    timeout: float = 60
    absent: str = ""  # a regular expression the output must not hold


CASES = []


def case(*args, **kwargs):
    CASES.append(Case(*args, **kwargs))


HOLD = "$SRC/scenarios/hold.yaml"
LOW = "$SRC/scenarios/paper/low_dynamic.yaml"
SHORT = "--set duration=0.05"
FIFO = "mkfifo fifo"
BIG = "truncate -s 70M big"  # sparse: over the 64 MiB that mmbench reads whole
# a run's output folder, made by hand (the report reads what a run writes)
RUN_DIR = ("mkdir -p r && echo '{\"status\": {\"state\": \"ok\"}, \"rms\": 1.5}' > r/metrics.json"
           " && echo '{\"command\": \"run\"}' > r/.mmbench-output")
# a PNG: its signature and an IHDR chunk's head, enough for the report's check of its type
PNG = "printf '\\x89PNG\\r\\n\\x1a\\n\\x00\\x00\\x00\\x0dIHDR' > "
SECRET = "echo 'root:SECRET-OF-THE-HOST:0:0' > victim/secret"
NOMINAL = "$SRC/models/ur5e_nominal.urdf"


def urdf_with(sed):
    """A URDF, the nominal UR5e's with a sed expression applied."""
    return f"sed '{sed}' {NOMINAL} > r.urdf"


# 1. libraries from the current folder: a planted library loads nowhere
PLANT = ("printf '#include <unistd.h>\\n__attribute__((constructor)) static void f(void) "
         "{ write(2, \"PLANTED\\\\n\", 8); }\\n' > p.c && "
         "for lib in libglfw.so.3 libOSMesa.so.8 libmujoco.so.2.2.2 libpng16.so.16 "
         "libyaml-cpp.so.0.7 libassimp.so.5 libtinyxml2.so.9 liborocos-kdl.so.1.5; do "
         "cc -shared -fPIC -o $lib p.c; done")
case("planted_library_mmbench_version", "$MM --version", 0, r"mmbench [0-9.]+",
     setup=PLANT, absent="PLANTED")
case("planted_library_mmbench_validate", f"$MM validate {HOLD}", 0, "ok", setup=PLANT,
     absent="PLANTED")
case("planted_library_python_import", "$PY -c 'import mmbench; print(mmbench.controller_ids())'",
     0, "C1", setup=PLANT, absent="PLANTED")

# 2. a planted link where mmbench stages, locks or replaces a folder is never followed
LINK_STAGING = "ln -s victim .o.mmbench-partial"
STAGING_REFUSED = r"\.o\.mmbench-partial is a symbolic link that mmbench did not make"
SWEEP = ("printf 'name: tiny\\nscenario: %s\\ncontrollers: [joint_pd]\\nseeds: 1\\n"
         "set: [duration=0.02]\\naxes:\\n  - {key: wall.stiffness, values: [1000]}\\n' "
         f"{HOLD} > tiny.yaml")
for name, cmd in [
    ("run", f"$MM run {HOLD} {SHORT} --out o"),
    ("run_force", f"$MM run {HOLD} {SHORT} --out o --force"),
    ("ablation", f"$MM ablation {HOLD} --controllers joint_pd --seeds 1 {SHORT} --out o"),
    ("ablation_force", f"$MM ablation {HOLD} --controllers joint_pd --seeds 1 {SHORT} --out o "
                       "--force"),
    ("sweep", "$MM sweep tiny.yaml --out o"),
    ("import_urdf", f"$MM import-urdf {NOMINAL} --out o"),
    ("coupling", "$MM coupling --out o"),
]:
    case(f"staging_link_{name}", cmd, 2, STAGING_REFUSED, setup=SWEEP + " && " + LINK_STAGING)
# a failed merge, like a failed sweep, leaves its staging folder for the next one (resumable)
MERGE_STAGING = (".m.mmbench-partial", ".m.mmbench-partial/*")
case("staging_link_merge", "$MM merge s1 --out o", 2, STAGING_REFUSED,
     leaves=("s1", "s1/*"), setup=SWEEP + " && $MM sweep tiny.yaml --out s1 && " + LINK_STAGING)
case("staging_link_over_existing_mmbench_folder", f"$MM run {HOLD} {SHORT} --out o --force", 2,
     STAGING_REFUSED, setup=f"$MM run {HOLD} {SHORT} --out o && " + LINK_STAGING)
case("staging_link_to_file", f"$MM run {HOLD} {SHORT} --out o", 2, STAGING_REFUSED,
     setup="ln -s victim/precious.txt .o.mmbench-partial")
case("staging_link_dangling", f"$MM run {HOLD} {SHORT} --out o", 2, STAGING_REFUSED,
     setup="ln -s victim/gone .o.mmbench-partial")
case("staging_is_a_file", f"$MM run {HOLD} {SHORT} --out o", 2,
     r"\.o\.mmbench-partial is no folder that mmbench did not make",
     setup="echo mine > .o.mmbench-partial")
case("out_is_a_link_to_a_folder", f"$MM run {HOLD} {SHORT} --out o --force", 2,
     "was not written by mmbench", setup="ln -s victim o")
case("out_is_a_link_to_an_mmbench_folder", f"$MM run {HOLD} {SHORT} --out o --force", 2,
     "was not written by mmbench", leaves=("real", "real/*"),
     setup=f"$MM run {HOLD} {SHORT} --out real && ln -s real o")
case("mark_is_a_link", f"$MM run {HOLD} {SHORT} --out victim --force", 2,
     "was not written by mmbench",
     setup=f"$MM run {HOLD} {SHORT} --out real && ln -s ../real/.mmbench-output "
           "victim/.mmbench-output",
     leaves=("real", "real/*"))
case("aside_link_is_removed_not_followed", f"$MM run {HOLD} {SHORT} --out o --force", 0, "",
     leaves=("o", "o/*", ".o.mmbench-old"),
     setup=f"$MM run {HOLD} {SHORT} --out o && ln -s victim .o.mmbench-old")
case("out_is_home", f"$MM run {HOLD} {SHORT} --out ~ --force", 2, "was not written by mmbench")
case("out_is_dot_in_victim", f"cd victim && $MM run {HOLD} {SHORT} --out . --force", 2,
     "was not written by mmbench")
case("out_is_root", f"$MM run {HOLD} {SHORT} --out / --force", 2, "")
case("out_is_a_file", f"$MM run {HOLD} {SHORT} --out victim/precious.txt --force", 2,
     "was not written by mmbench")

# 3. report and merge read nothing outside the folder they read
NO_SECRET = " && ! grep -q 'SECRET-OF-THE-HOST' r/report.html && " \
            "! grep -q \"$(base64 -w0 victim/secret | head -c 24)\" r/report.html"
for name, plant in [
    ("readme", "ln -s ../victim/secret r/README.md"),
    ("figure", "ln -s ../victim/secret r/plot.png"),
    ("figure_to_a_real_png", PNG + "victim/real.png && ln -s ../victim/real.png r/plot.png"),
    ("figures_folder", "mkdir -p r && ln -s ../victim r/figures"),
    ("mark", "rm r/.mmbench-output && ln -s ../victim/secret r/.mmbench-output"),
    ("resolved_scenario", "ln -s ../victim/secret r/scenario.resolved.yaml"),
    ("video", "ln -s ../victim/secret r/run.mp4"),
    ("video_folder", "ln -s ../victim r/videos"),
    ("scenarios_folder", "ln -s ../victim r/scenarios"),
    ("frames_folder", "ln -s ../victim r/frames"),
    ("root_folder_link", "ln -s / r/root"),
]:
    case(f"report_link_{name}", "$MM report r" + NO_SECRET, 0, "wrote r/report.html",
         leaves=("r/report.html",),
         setup=SECRET + " && " + RUN_DIR + " && " + plant)
case("report_link_readme_image", "$MM report r" + NO_SECRET, 0, "",
     leaves=("r/report.html",),
     setup=SECRET + " && " + RUN_DIR + " && ln -s ../victim/secret r/x.png && "
           "echo '![x](x.png) ![y](../victim/secret)' > r/README.md")
case("report_link_metrics_json", "$MM report r", 2, "not an mmbench output folder",
     setup=SECRET + " && mkdir r && ln -s ../victim/secret r/metrics.json")
ABLATION_DIR = ("mkdir -p a && echo '{\"scenarios\": [\"s\"], \"controllers\": [\"C1\"], "
                "\"runs\": [], \"provenance\": {\"mmbench\": \"0\", \"git\": \"x\", "
                "\"mujoco\": \"2.2.2\", \"scenario_hashes\": [\"h\"]}}' > a/summary.json")
case("report_ablation_plain", "$MM report a", 0, "wrote a/report.html",
     leaves=("a/report.html",), setup=ABLATION_DIR)
case("report_link_ablation_summary", "$MM report a", 2, "not an mmbench output folder",
     setup="mkdir a && echo '{}' > victim/summary.json && ln -s ../victim/summary.json "
           "a/summary.json")
case("report_link_ablation_table", "$MM report a && ! grep -q SECRET-OF a/report.html", 0, "",
     leaves=("a/report.html",),
     setup=SECRET + " && " + ABLATION_DIR + " && ln -s ../victim/secret a/table.md")
case("report_link_ablation_claims", "$MM report a && ! grep -q SECRET-OF a/report.html", 0, "",
     leaves=("a/report.html",),
     setup=SECRET + " && " + ABLATION_DIR + " && ln -s ../victim/secret a/claims.txt")
case("report_link_check_claims_summary", "$MM check-claims a", 2, "",
     setup="mkdir a && mkfifo a/summary.json", timeout=20)
MERGE_SETUP = SWEEP + " && $MM sweep tiny.yaml --out s1 && cp -r s1 victim/s2 && "
case("merge_link_metrics_json", "$MM merge s1 --out m", 2,
     r"metrics\.json: cannot read: is reached through a symbolic link",
     leaves=("s1", "s1/**") + MERGE_STAGING,
     setup=MERGE_SETUP + "m=$(ls -d s1/runs/*/metrics.json) && rm $m && "
           "ln -s ../../../victim/s2/${m#s1/} $m")
case("merge_link_runs_folder", "$MM merge s1 --out m", 0, "", leaves=("s1", "s1/**", "m", "m/**"),
     setup=MERGE_SETUP + "rm -r s1/runs && ln -s ../victim/s2/runs s1/runs && "
           "echo check")
case("merge_link_sweep_json", "$MM merge s1 --out m", 2, "symbolic link",
     leaves=("s1", "s1/**"),
     setup=MERGE_SETUP + "rm s1/sweep.json && ln -s ../victim/s2/sweep.json s1/sweep.json")
case("merge_fifo_metrics_json", "$MM merge s1 --out m", 2, "not a regular file",
     leaves=("s1", "s1/**") + MERGE_STAGING, timeout=20,
     setup=MERGE_SETUP + "m=$(ls -d s1/runs/*/metrics.json) && rm $m && mkfifo $m")

# embedded files: by type and within the size limit
case("report_text_named_png", "$MM report r && grep -q 'not embedded: its bytes are not those "
     "of a png file' r/report.html", 0, "", leaves=("r/report.html",),
     setup=RUN_DIR + " && echo 'not an image' > r/fake.png")
case("report_huge_png", "$MM report r && grep -q 'larger than mmbench reads' r/report.html", 0,
     "", leaves=("r/report.html",), setup=RUN_DIR + " && " + PNG + "r/huge.png && "
     "truncate -s 400M r/huge.png", timeout=30)
case("report_real_png_embedded", "$MM report r && grep -q 'data:image/png;base64,iVBORw0KGgo' "
     "r/report.html", 0, "", leaves=("r/report.html",), setup=RUN_DIR + " && " + PNG + "r/a.png")
case("report_text_named_mp4", "$MM report r && grep -q 'not embedded' r/report.html", 0, "",
     leaves=("r/report.html",), setup=RUN_DIR + " && echo 'no video' > r/v.mp4")
case("report_huge_readme", "$MM report r", 2, "larger than mmbench reads",
     setup=RUN_DIR + " && truncate -s 70M r/README.md", timeout=30)
case("report_fifo_readme", "$MM report r", 0, "", leaves=("r/report.html",),
     setup=RUN_DIR + " && mkfifo r/README.md", timeout=20)
case("report_fifo_metrics", "$MM report r", 2, "not an mmbench output folder",
     setup="mkdir r && mkfifo r/metrics.json", timeout=20)
case("report_device_figure", "$MM report r", 0, "", leaves=("r/report.html",),
     setup=RUN_DIR + " && ln -s /dev/zero r/zero.png", timeout=20)

# 5. crashes: long markdown lines, big data URIs, deep JSON
for name, line in [("bracket", "["), ("image", "!["), ("bold", "**"), ("backtick", "`"),
                   ("link_open", "[a]("), ("pipe", "|")]:
    case(f"report_long_line_{name}", "$MM report r", 0, "wrote", leaves=("r/report.html",),
         setup=RUN_DIR + f" && $PY -c 'print(\"{line}\" * 50000)' > r/README.md", timeout=30)
case("report_data_uri_image", "$MM report r", 0, "wrote", leaves=("r/report.html",),
     setup=RUN_DIR + " && $PY -c 'print(\"![x](data:image/png;base64,\" + \"A\" * 25000 + \")\")'"
     " > r/README.md", timeout=30)
case("report_long_table_cell", "$MM report r", 0, "wrote", leaves=("r/report.html",),
     setup=RUN_DIR + " && $PY -c 'print(\"| a |\\n|---|\\n| \" + \"[x\" * 30000 + \" |\")' > "
     "r/README.md", timeout=30)
case("report_many_brackets_and_links", "$MM report r && grep -q '<strong>b</strong>' "
     "r/report.html", 0, "", leaves=("r/report.html",),
     setup=RUN_DIR + " && $PY -c 'print(\"[a](b) \" * 20000 + \"**b**\")' > r/README.md",
     timeout=30)
case("report_deep_metrics_json", "$MM report r", 2, "nests deeper than 64 levels",
     setup="mkdir r && $PY -c 'print(\"{\\\"status\\\": \" * 200000 + \"1\" + \"}\" * 200000)' "
           "> r/metrics.json", timeout=30)
case("report_deep_array_json", "$MM report r", 2, "nests deeper than 64 levels",
     setup="mkdir r && $PY -c 'print(\"{\\\"status\\\": {}, \\\"x\\\": \" + \"[\" * 200000 + "
           "\"]\" * 200000 + \"}\")' > r/metrics.json", timeout=30)
case("report_metrics_not_json", "$MM report r", 2, "not JSON",
     setup="mkdir r && head -c 4096 /dev/urandom > r/metrics.json")
case("report_metrics_wrong_types", "$MM report r", 2, "",
     setup="mkdir r && echo '{\"status\": 5}' > r/metrics.json")
case("report_not_a_folder", "$MM report victim/precious.txt", 2, "not a folder")
case("report_no_folder", "$MM report nowhere", 2, "no such folder")
case("report_empty_folder", "$MM report victim", 2, "not an mmbench output folder")
case("merge_deep_metrics", "$MM merge s1 --out m", 2, "nests deeper", leaves=("s1", "s1/**"),
     setup=MERGE_SETUP + "sed -i 's/}$/}/' s1/sweep.json && "
           "$PY -c 'print(\"[\" * 100000 + \"]\" * 100000)' > s1/sweep.json", timeout=30)

# 13. report --out
case("report_out_empty", "$MM report r --out ''", 2, r"--out: .*is empty", setup=RUN_DIR)
case("report_out_own_metrics", "$MM report r --out r/metrics.json", 2,
     "would replace what the report reads", setup=RUN_DIR)
case("report_out_own_summary", "$MM report a --out a/summary.json", 2,
     "would replace what the report reads", setup=ABLATION_DIR)
case("report_out_own_readme_relative", "cd r && $MM report . --out ./README.md", 2,
     "would replace what the report reads", setup=RUN_DIR + " && echo hi > r/README.md")
case("report_out_under_a_file", "$MM report r --out victim/precious.txt/x.html", 2,
     r"--out: .*is not a folder", setup=RUN_DIR)
case("report_out_etc_hostname", "$MM report r --out /etc/hostname/x", 2,
     r"--out: .*is not a folder", setup=RUN_DIR)
case("report_out_a_folder", "$MM report r --out victim", 2, r"--out: .*is a folder",
     setup=RUN_DIR)
case("report_out_elsewhere", "$MM report r --out page.html", 0, "wrote page.html",
     leaves=("page.html",), setup=RUN_DIR)
case("report_out_new_folder", "$MM report r --out pages/p.html", 0, "wrote pages/p.html",
     leaves=("pages", "pages/p.html"), setup=RUN_DIR)

# 8. only regular files are read, within a size limit
for name, path, why in [("dev_zero", "/dev/zero", "a character device"),
                        ("dev_urandom", "/dev/urandom", "a character device"),
                        ("dev_null", "/dev/null", "a character device"),
                        ("fifo", "fifo", "a FIFO"),
                        ("folder", "victim", "is a folder"),
                        ("big", "big", "larger than mmbench reads"),
                        ("missing", "gone.yaml", "no such file \\(looked in")]:
    setup = FIFO if path == "fifo" else BIG if path == "big" else ""
    case(f"validate_{name}", f"$MM validate {path}", 2, why, setup=setup, timeout=20)
    case(f"run_scenario_{name}", f"$MM run {path} --out o", 2, why, setup=setup, timeout=20)
for key in ("robot.scene", "robot.nominal_urdf"):
    for name, path, why in [("dev_zero", "/dev/zero", "a character device"),
                            ("dev_urandom", "/dev/urandom", "a character device"),
                            ("fifo", "$PWD/fifo", "a FIFO"),
                            ("folder", "$PWD/victim", "")]:
        case(f"{key.replace('.', '_')}_{name}", f"$MM run {HOLD} --set {key}={path} --out o", 2,
             key + ".*" + why, setup=FIFO, timeout=20)
case("import_urdf_dev_zero", "$MM import-urdf /dev/zero --out o", 2, "a character device",
     timeout=20)
case("import_urdf_dev_urandom", "$MM import-urdf /dev/urandom --out o", 2, "a character device",
     timeout=20)
case("import_urdf_fifo", "$MM import-urdf fifo --out o", 2, "a FIFO", setup=FIFO, timeout=20)
case("import_urdf_big", "$MM import-urdf big --out o", 2, "larger than mmbench reads",
     setup=BIG, timeout=20)
# a chain of 100,000 fixed links past the flange: refused before any recursive walk of the tree
DEEP_URDF = ("$PY -c \"import sys; s = open(sys.argv[1]).read(); "
             "chain = ''.join('<link name=\\'x%d\\'/><joint name=\\'jx%d\\' type=\\'fixed\\'>"
             "<parent link=\\'%s\\'/><child link=\\'x%d\\'/></joint>' "
             "% (i, i, 'x%d' % (i - 1) if i else 'tool0', i) for i in range(100000)); "
             "open('r.urdf', 'w').write(s.replace('</robot>', chain + '</robot>'))\" " + NOMINAL)
case("import_urdf_deep_chain", "$MM import-urdf r.urdf --out o", 2,
     "r.urdf: its tree of links is deeper than 256", setup=DEEP_URDF, timeout=60)
case("sweep_fifo", "$MM sweep fifo --out o", 2, "a FIFO", setup=FIFO, timeout=20)
case("sweep_dev_zero", "$MM sweep /dev/zero --out o", 2, "a character device", timeout=20)
case("ablation_fifo", "$MM ablation fifo --out o", 2, "a FIFO", setup=FIFO, timeout=20)
case("render_fifo", "$MM render fifo --out o", 2, "a FIFO", setup=FIFO, timeout=20)
case("plugin_dev_zero", f"$MM validate {HOLD} --plugin /dev/zero", 2, "plug-in refused",
     timeout=20)
case("plugin_fifo", f"$MM validate {HOLD} --plugin $PWD/fifo", 2, "plug-in refused",
     setup=FIFO, timeout=20)
case("plugin_folder", f"$MM validate {HOLD} --plugin $PWD/victim", 2, "plug-in refused")
case("plugin_text_file", f"$MM validate {HOLD} --plugin $PWD/victim/precious.txt", 2,
     "plug-in refused")
case("plugin_missing", f"$MM validate {HOLD} --plugin $PWD/gone.so", 2, "plug-in refused")

# NaN and inf everywhere a number goes
NUMBER_KEYS = ["duration", "physics.timestep", "control.period", "wall.stiffness",
               "wall.damping", "wall.face_y", "wall.friction", "base.motion.forward_speed",
               "sensors.ft_force_noise", "sensors.odom_linear_noise", "task.contact_depth",
               "task.force_ramp", "metrics.runaway_error", "output.record_period",
               "robot.payload_mass", "nominal.mass_scale"]
for key in NUMBER_KEYS:
    for value in ("nan", "inf", "-inf"):
        case(f"set_{key.replace('.', '_')}_{value.replace('-', 'minus_')}",
             f"$MM run {HOLD} --set {key}={value} --out o", 2, key, timeout=20)
for name, text in [("nan", ".nan"), ("inf", ".inf"), ("minus_inf", "-.inf"),
                   ("huge", "1e999"), ("hex", "0x1p5000")]:
    case(f"yaml_duration_{name}", "$MM validate s.yaml", 2, "duration",
         setup=f"sed 's/^duration: .*/duration: {text}/' {HOLD} > s.yaml && "
               f"sed -i 's#\\.\\./models#$SRC/models#' s.yaml")
case("yaml_initial_q_nan", "$MM validate s.yaml", 2, "initial_q",
     setup=f"sed 's/initial_q: .*/initial_q: [.nan, 0, 0, 0, 0, 0]/' {HOLD} > s.yaml && "
           "sed -i 's#\\.\\./models#$SRC/models#' s.yaml")
case("sweep_axis_value_nan", "$MM validate sw.yaml", 2, r"axes\[0\]",
     setup=SWEEP.replace("values: [1000]", "values: [nan]").replace("tiny.yaml", "sw.yaml"))
case("sweep_range_from_nan", "$MM validate sw.yaml", 2, "from",
     setup=SWEEP.replace("values: [1000]", "range: {from: .nan, to: 1, steps: 2}")
     .replace("tiny.yaml", "sw.yaml"))
case("coupling_set_nan", "$MM coupling --set wall.stiffness=nan --out o", 2, "wall.stiffness")
case("ablation_set_inf", f"$MM ablation {HOLD} --set duration=inf --out o", 2, "duration")

# 7. counts checked and bounded before anything is allocated
def sweep_axes(axes):
    """A sweep file sw.yaml of these axes (YAML flow maps)."""
    body = "\\n".join("  - " + a for a in axes)
    return (f"printf 'name: big\\nscenario: {HOLD}\\ncontrollers: [joint_pd]\\nseeds: 1\\n"
            f"axes:\\n{body}\\n' > sw.yaml")


case("sweep_steps_huge", "$MM validate sw.yaml", 2, r"steps.*1000000",
     setup=sweep_axes(["{key: wall.stiffness, range: {from: 1, to: 2, steps: 100000000}}"]),
     timeout=20)
case("sweep_steps_int_overflow", "$MM validate sw.yaml", 2, "steps",
     setup=sweep_axes(["{key: wall.stiffness, range: {from: 1, to: 2, steps: 99999999999}}"]),
     timeout=20)
case("sweep_steps_zero", "$MM validate sw.yaml", 2, "steps",
     setup=sweep_axes(["{key: wall.stiffness, range: {from: 1, to: 2, steps: 0}}"]))
case("sweep_steps_negative", "$MM validate sw.yaml", 2, "steps",
     setup=sweep_axes(["{key: wall.stiffness, range: {from: 1, to: 2, steps: -3}}"]))
case("sweep_ten_axes_of_100", "$MM validate sw.yaml", 2, r"axes: .*exceed 1000000 runs",
     setup=sweep_axes([f"{{key: {k}, range: {{from: 0.1, to: 0.2, steps: 100}}}}" for k in [
         "wall.stiffness", "wall.damping", "wall.friction", "base.motion.forward_speed",
         "sensors.ft_force_noise", "sensors.odom_linear_noise", "task.contact_depth",
         "task.force_ramp", "metrics.runaway_error", "robot.payload_mass"]]), timeout=20)
case("sweep_64_axes_of_2", "$MM validate sw.yaml", 2, r"exceed 1000000 runs",
     setup=sweep_axes([f"{{key: wall.stiffness{i}, values: [1, 2]}}" for i in range(64)]),
     timeout=20)
case("sweep_seeds_huge", "$MM validate sw.yaml", 2, "seeds",
     setup=sweep_axes(["{key: wall.stiffness, values: [1]}"]).replace("seeds: 1",
                                                                       "seeds: 100000000"))
case("sweep_seeds_zero", "$MM validate sw.yaml", 2, "seeds",
     setup=sweep_axes(["{key: wall.stiffness, values: [1]}"]).replace("seeds: 1", "seeds: 0"))
case("validate_bad_sweep_prints_no_ok", "$MM validate sw.yaml", 2, "steps",
     setup=sweep_axes(["{key: wall.stiffness, range: {from: 1, to: 2, steps: 100000000}}"]),
     absent=r": ok")
case("ablation_seeds_huge", f"$MM ablation {HOLD} --seeds 100000000 --out o", 2, "--seeds",
     timeout=20)
case("ablation_seeds_product", f"$MM ablation {HOLD} {HOLD} --controllers C1,C2,C3,C4 "
     "--seeds 20000 --out o", 2, r"--seeds.*exceed 100000 runs", timeout=20)
case("ablation_seeds_zero", f"$MM ablation {HOLD} --seeds 0 --out o", 2, "--seeds")
case("ablation_seeds_negative", f"$MM ablation {HOLD} --seeds -1 --out o", 2, "--seeds")
case("ablation_seeds_float", f"$MM ablation {HOLD} --seeds 1.5 --out o", 2, "--seeds")
case("ablation_seeds_exponent", f"$MM ablation {HOLD} --seeds 1e20 --out o", 2, "--seeds")
case("ablation_jobs_zero", f"$MM ablation {HOLD} --jobs 0 --out o", 2, "--jobs")
case("ablation_jobs_huge", f"$MM ablation {HOLD} --jobs 100000000 --out o", 2, "--jobs")
case("sweep_jobs_huge", "$MM sweep tiny.yaml --jobs 99999999999999999999 --out o", 2, "--jobs",
     setup=SWEEP)
case("sweep_shard_bad", "$MM sweep tiny.yaml --shard 3/2 --out o", 2, "--shard", setup=SWEEP)
case("sweep_shard_zero", "$MM sweep tiny.yaml --shard 0/0 --out o", 2, "--shard", setup=SWEEP)

# 4 and 6. plug-ins that misbehave
def plugin(kind):
    return f"$PLUG/lib{kind}.so"


for kind, reason in [("nan_torque", r"non-finite torque: tau\[1\] = nan"),
                     ("inf_torque", r"non-finite torque: tau\[0\] = inf"),
                     ("resized_tau", "resized tau to 3 entries")]:
    case(f"plugin_{kind}", f"$MM run {HOLD} --plugin {plugin('misbehaving_' + kind)} "
         f"--controller wrong {SHORT} --out o && false || "
         f"(test $? = 3 && grep -q '\"failed\"' o/metrics.json && "
         f"grep -qF '{reason.replace(chr(92), '')}' o/metrics.json)", 0, "", leaves=("o", "o/*"))
    case(f"plugin_{kind}_ablation", f"$MM ablation {HOLD} --plugin "
         f"{plugin('misbehaving_' + kind)} --controllers wrong --seeds 1 {SHORT} --out o; "
         "grep -q '\"failed\"' o/summary.json", 0, "", leaves=("o", "o/**"))
case("plugin_null_factory", f"$MM run {HOLD} --plugin {plugin('misbehaving_null_factory')} "
     f"--controller wrong {SHORT} --out o", 1, "its factory made none")
case("plugin_factory_throws_int", f"$MM run {HOLD} --plugin "
     f"{plugin('misbehaving_factory_throws_int')} --controller wrong {SHORT} --out o", 1,
     "not a std::exception")
case("plugin_registration_throws_int", f"$MM validate {HOLD} --plugin "
     f"{plugin('misbehaving_registration_throws_int')}", 2,
     "its registration failed: it threw something not a std::exception")
for kind, reason in [("other_abi", "plug-in interface"), ("scenario_key", "a key of the scenario"),
                     ("built_in_id", "registered already"), ("unsafe_id", "no safe name"),
                     ("no_controller", "registers no controller"), ("throws", "added twice")]:
    case(f"plugin_refused_{kind}", f"$MM run {HOLD} --plugin {plugin('refused_' + kind)} "
         "--out o", 2, reason)

# the Python module
PY_HEAD = "import math, mmbench, numpy as np\n"
GRAVITY = ("class C(mmbench.Controller):\n"
           "    def configure(self, context): pass\n"
           "    def update(self, state, ref, model): return {ret}\n")


def python(name, body, code, pattern, **kwargs):
    case(f"python_{name}", "$PY - <<EOF\n" + PY_HEAD + body + "\nEOF", code, pattern, **kwargs)


for name, default in [("nan", "float('nan')"), ("inf", "math.inf"), ("minus_inf", "-math.inf"),
                      ("list_nan", "[1.0, float('nan')]")]:
    python(f"default_{name}",
           GRAVITY.format(ret="model.G") +
           f"mmbench.register_controller('c', C, params={{'kp': {default}}})", 1,
           "parameter 'kp': the default .* is not finite")
for name, ret, reason in [
        ("nan_torque", "model.G * float('nan')", "non-finite torque"),
        ("inf_torque", "model.G + math.inf", "non-finite torque"),
        ("short_torque", "model.G[:3]", "update must return 6"),
        ("string_torque", "'torque'", "update must return"),
        ("none_torque", "None", "update must return")]:
    python(name, GRAVITY.format(ret=ret) +
           "mmbench.register_controller('c', C)\n"
           f"r = mmbench.run('{HOLD}', controller='c', overrides={{'duration': 0.05}})\n"
           "print(r.status['state'], r.status['reason'])\n"
           "assert r.status['state'] == 'failed'", 0, "failed .*" + reason)
python("run_fifo_scenario", "mmbench.run('fifo')", 1, "InputError.*a FIFO", setup=FIFO,
       timeout=20)
python("load_dev_zero", "mmbench.load_scenario('/dev/zero')", 1, "InputError.*character device",
       timeout=20)
python("ablation_staging_link", f"mmbench.ablation(['{HOLD}'], controllers=['joint_pd'], seeds=1, "
       "out='o', overrides={'duration': 0.05})", 1,
       "InputError.*symbolic link that mmbench did not make", setup=LINK_STAGING)
python("ablation_seeds_huge", f"mmbench.ablation(['{HOLD}'], seeds=100000000, out='o')", 1,
       "InputError.*seeds", timeout=20)
python("override_nan", f"mmbench.run('{HOLD}', overrides={{'wall.stiffness': float('nan')}})",
       1, "InputError.*wall.stiffness")

# 10. import-urdf: numbers no robot has
ARM_LINK = "s#<link name=\"upper_arm_link\">#<link name=\"upper_arm_link\">"
for name, sed, pattern in [
        ("limits_out_of_order", 's/lower="-3.141592653589793" upper="3.141592653589793"/'
         'lower="2" upper="1"/', r"joint 'elbow_joint': limit lower is 2; it is above"),
        ("limit_nan", 's/lower="-3.141592653589793"/lower="nan"/', "joint 'elbow_joint': <limit> lower is 'nan'"),
        ("effort_negative", '0,/effort="150"/s//effort="-5"/', "limit effort is -5"),
        ("velocity_negative", '0,/velocity="3.14"/s//velocity="-1"/', "limit velocity is -1"),
        ("mass_huge", 's/<mass value="8.058"\\/>/<mass value="1e308"\\/>/',
         "link 'upper_arm_link': mass is 1e\\+308"),
        ("mass_nan", 's/<mass value="8.058"\\/>/<mass value="nan"\\/>/', "link 'upper_arm_link': <mass> value is 'nan'"),
        ("mass_negative", 's/<mass value="8.058"\\/>/<mass value="-1"\\/>/', "mass is -1"),
        ("inertia_inf", '0,/ixx="0.01505885"/s//ixx="inf"/', "<inertia> ixx is 'inf'"),
        ("origin_nan", 's/xyz="0 0 0.1625"/xyz="0 nan 0.1625"/', "joint 'shoulder_pan_joint': <origin> xyz is '0 nan 0.1625'"),
        ("axis_nan", '0,/<axis xyz="0 0 1"\\/>/s//<axis xyz="nan 0 1"\\/>/', "<axis> xyz is 'nan 0 1'"),
        ("box_nan", ARM_LINK + '<collision><geometry><box size="0.1 nan 0.1"/></geometry>'
         '</collision>#', "link 'upper_arm_link': <box> size is '0.1 nan 0.1'"),
        ("box_zero", ARM_LINK + '<collision><geometry><box size="0 0.1 0.1"/></geometry>'
         '</collision>#', "collision box size is 0"),
        ("cylinder_negative", ARM_LINK + '<visual><geometry><cylinder radius="-1" length="1"/>'
         '</geometry></visual>#', "visual cylinder radius is -1"),
        ("sphere_inf", ARM_LINK + '<collision><geometry><sphere radius="inf"/></geometry>'
         '</collision>#', "<sphere> radius is 'inf'"),
        ("mesh_scale_nan", ARM_LINK + '<visual><geometry><mesh filename="m.stl" '
         'scale="1 nan 1"/></geometry></visual>#', "<mesh> scale is '1 nan 1'"),
        ("mesh_scale_zero", ARM_LINK + '<collision><geometry><mesh filename="m.stl" '
         'scale="0 1 1"/></geometry></collision>#', "collision mesh scale is 0"),
        ("xacro_include", 's#<robot name="ur5e_nominal">#<robot name="ur5e_nominal" '
         'xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:include filename="x.xacro"/>#',
         "is xacro, not URDF: expand it first"),
        ("xacro_macro", 's#<link name="base_link"/>#<xacro:macro name="m"/><link '
         'name="base_link"/>#', "is xacro"),
        ("package_without_path", ARM_LINK + '<visual><geometry><mesh filename="package://pkg"/>'
         '</geometry></visual>#', "names no file in a package"),
        ("package_empty", ARM_LINK + '<visual><geometry><mesh filename="package:///m.stl"/>'
         '</geometry></visual>#', "names no file in a package"),
        ("mesh_name_too_long", ARM_LINK + '<visual><geometry><mesh filename="' + "m" * 300 +
         '.stl"/></geometry></visual>#', "mesh file not found"),
        ("not_xml", "s#</robot>##", "not valid XML")]:
    case(f"import_urdf_{name}", "$MM import-urdf r.urdf --out o", 2, pattern,
         setup=urdf_with(sed))

# scenario files of strangers: deep, huge, binary, bombs
case("yaml_deep_flow", "$MM validate s.yaml", 2, "s.yaml",
     setup="$PY -c 'print(\"name: \" + \"[\" * 100000)' > s.yaml", timeout=30)
case("yaml_deep_block", "$MM validate s.yaml", 2, "s.yaml",
     setup="$PY -c 'print(\"\\n\".join(\" \" * i + \"k%d:\" % i for i in range(3000)) + \" 1\")'"
           " > s.yaml", timeout=30)
case("yaml_alias_bomb", "$MM validate s.yaml", 2, "s.yaml",
     setup="$PY -c 'print(\"a: &a [x,x,x,x,x,x,x,x,x]\\n\" + \"\\n\".join(\"%s: &%s [*%s,*%s,*%s,"
           "*%s,*%s,*%s,*%s,*%s,*%s]\" % ((chr(98+i),)*2 + (chr(97+i),)*9) for i in range(8)))'"
           " > s.yaml", timeout=30)
case("yaml_binary", "$MM validate s.yaml", 2, "s.yaml",
     setup="head -c 10000 /dev/urandom > s.yaml")
case("yaml_long_line", "$MM validate s.yaml", 2, r"characters in all\)",
     setup="$PY -c 'print(\"name: \" + \"x\" * 10000000)' > s.yaml", timeout=60)
case("yaml_empty", "$MM validate s.yaml", 2, "empty", setup=": > s.yaml")
case("yaml_many_keys", "$MM validate s.yaml", 2, "unknown key",
     setup="$PY -c 'print(\"\\n\".join(\"k%d: 1\" % i for i in range(50000)))' > s.yaml",
     timeout=60)
case("scenario_path_traversal_name", f"$MM run {HOLD} --set name=../../victim --out o {SHORT}",
     (0, 2), "", leaves=("o", "o/*"))
case("set_without_value", f"$MM run {HOLD} --set duration --out o", 2, "duration")
case("set_unknown_key", f"$MM run {HOLD} --set nosuch.key=1 --out o", 2, "nosuch")
case("set_wrong_type", f"$MM run {HOLD} --set duration=[1,2] --out o", 2, "duration")
case("set_initial_q_short", f"$MM run {HOLD} --set robot.initial_q=[0] --out o", 2, "initial_q")
case("out_name_too_long", f"$MM run {HOLD} {SHORT} --out " + "x" * 5000, (1, 2), "")
case("unknown_command", "$MM frobnicate", (1, 2), "")
case("unknown_option", f"$MM run {HOLD} --frobnicate --out o", (1, 2), "frobnicate")
case("controller_unknown", f"$MM run {HOLD} --controller nosuch --out o", 2, "nosuch")
case("controller_path_like", f"$MM run {HOLD} --controller ../../x --out o", 2, "")

# 9. signals: an interrupted command leaves no folder that looks complete
# (set -m: a job started in the background of a shell without job control ignores SIGINT);
# each interrupted command takes many times longer than the wait before its signal
case("sigint_ablation", f"set -m; $MM ablation {LOW} --controllers C1 --seeds 40 --jobs 1 --out o & "
     "sleep 3; kill -INT $!; wait $!; echo exit=$?; test ! -e o", 0, "exit=130",
     leaves=(".o.mmbench-partial", ".o.mmbench-partial/**"), timeout=60)
case("sigterm_run", f"set -m; $MM run {LOW} --set duration=3600 --out o & sleep 2; kill -TERM $!; "
     "wait $!; echo exit=$?; "
     "test ! -e o", 0, "exit=143", leaves=(".o.mmbench-partial", ".o.mmbench-partial/**"),
     timeout=60)
case("sigint_then_resume_ablation",
     f"set -m; $MM ablation {HOLD} --controllers joint_pd --seeds 80 --jobs 1 --set duration=20 "
     "--out o & sleep 1.5; kill -INT $!; wait $!; "
     f"$MM ablation {HOLD} --controllers joint_pd --seeds 80 --jobs 1 --set duration=20 --out o"
     " && test -f o/summary.json", 0, "", leaves=("o", "o/**"), timeout=90)

# a run's wall-clock limit: a run past it fails naming it; bad values refused naming the option;
# a resumed ablation or sweep runs again what a limit stopped
case("time_limit_run", f"$MM run {HOLD} --set duration=3600 --time-limit 0.5 --out o", 3,
     r"failed at t = [0-9.]+ s: wall-clock limit of 0\.5 s reached at t = [0-9.]+ s",
     leaves=("o", "o/*"), timeout=30)
case("time_limit_ablation", f"$MM ablation {HOLD} --controllers joint_pd --seeds 2 "
     "--set duration=3600 --time-limit 0.3 --out o && "
     "grep -c '\"time_limit\": 0.3' o/runs/hold/joint_pd/seed_*/metrics.json", 0,
     "seed_1/metrics.json:1\n.*seed_2/metrics.json:1",
     leaves=("o", "o/**"), timeout=30)
for command, args in [("run", f"{HOLD}"), ("ablation", f"{HOLD} --seeds 1"),
                      ("sweep", "tiny.yaml")]:
    for name, value in [("zero", "0"), ("negative", "-1"), ("nan", "nan"), ("inf", "inf"),
                        ("text", "soon"), ("tiny", "1e-9")]:
        case(f"time_limit_{command}_{name}", f"$MM {command} {args} --time-limit {value} --out o",
             2, f"--time-limit.*'{value}'", setup=SWEEP)
case("time_limit_then_resume_sweep",
     "$MM sweep tiny.yaml --out o --jobs 1 --time-limit 0.001 && false || "
     "$MM sweep tiny.yaml --out o --jobs 1", 0,
     r"1 runs in this shard, 0 already done, 1 run now \(0 failed",
     setup=SWEEP.replace("duration=0.02", "duration=2"), leaves=("o", "o/**"), timeout=60)
case("time_limit_then_resume_ablation",
     f"set -m; $MM ablation {HOLD} --controllers joint_pd --seeds 4 --jobs 1 --set duration=40 "
     "--time-limit 0.1 --out o & "
     "until test -e .o.mmbench-partial/runs/hold/joint_pd/seed_1/metrics.json; do sleep 0.01; "
     "done; kill -KILL $!; wait $!; grep -q time_limit "
     ".o.mmbench-partial/runs/hold/joint_pd/seed_1/metrics.json && "
     f"$MM ablation {HOLD} --controllers joint_pd --seeds 4 --jobs 1 --set duration=40 --out o "
     "&& ! grep -l time_limit o/runs/hold/joint_pd/seed_*/metrics.json", 0, "",
     leaves=("o", "o/**"), timeout=120)

# a Python controller that hangs: the first Ctrl-C stops it (KeyboardInterrupt, and the script
# goes on), and so does a run's wall-clock limit
HANG = ("cat > hang.py <<EOF\nimport sys, time, mmbench\n"
        "class Hang(mmbench.Controller):\n"
        "    def update(self, state, reference, model):\n"
        "        print('hanging', flush=True)\n"
        "        {body}\n"
        "mmbench.register_controller('hang', Hang)\n"
        "try:\n    {call}\nexcept KeyboardInterrupt:\n    print('KeyboardInterrupt')\n"
        "print('went on')\nEOF")
HANG_ABLATION = (f"mmbench.ablation(['{HOLD}'], controllers=['hang'], seeds=2, jobs={{jobs}}, "
                 "out='o'{limit})")
for name, body, call in [
        ("run_loop", "while True: pass", f"mmbench.run('{HOLD}', controller='hang')"),
        ("run_sleep", "time.sleep(1e9)", f"mmbench.run('{HOLD}', controller='hang')"),
        ("ablation_loop", "while True: pass", HANG_ABLATION.format(jobs=1, limit="")),
        ("ablation_polling", "while True: time.sleep(0.01)",
         HANG_ABLATION.format(jobs=2, limit=""))]:
    case(f"python_hang_{name}_ctrl_c", "set -m; $PY hang.py > log & "
         "until grep -q hanging log; do sleep 0.02; done; sleep 0.3; kill -INT $!; wait $!; "
         "echo exit=$?; cat log; test ! -e o", 0, "exit=0(.|\n)*KeyboardInterrupt\nwent on",
         setup=HANG.format(body=body, call=call),
         leaves=("hang.py", "log", ".o.mmbench-partial", ".o.mmbench-partial/**"), timeout=30)
for name, call in [("run", f"print(mmbench.run('{HOLD}', controller='hang', "
                           "time_limit=0.5).status['reason'])"),
                   ("ablation", HANG_ABLATION.format(jobs=2, limit=", time_limit=0.5") +
                    "; print(open('o/runs/hold/hang/seed_2/metrics.json').read())")]:
    case(f"python_hang_{name}_time_limit", "$PY hang.py", 0,
         "wall-clock limit of 0.5 s reached at t = 0 s(.|\n)*went on",
         setup=HANG.format(body="while True: pass", call=call),
         leaves=("hang.py", "o", "o/**"), timeout=30)
for name, value in [("nan", "float('nan')"), ("negative", "-1"), ("zero", "0")]:
    python(f"time_limit_{name}", f"mmbench.run('{HOLD}', time_limit={value})", 1,
           "InputError: time_limit: must be a number of seconds")

# the wall's law and the tool: non-finite or out-of-range values refused, a tool that is no sphere
for key, value, why in [("robot.tool_radius", "nan", "must be a number"),
                        ("robot.tool_radius", "inf", "must be"),
                        ("robot.tool_radius", "0.5", "must be <= 0.03"),
                        ("metrics.tool_penetration_limit", "-1", "must be >= 0.01"),
                        ("wall.stiffness", "nan", "must be a number"),
                        ("wall.damping", "-inf", "must be")]:
    case(f"wall_{key.replace('.', '_')}_{value.replace('-', 'minus_')}",
         f"$MM run {HOLD} --set {key}={value} --out o", 2, f"{key}.*{why}")
case("tool_tip_not_a_sphere",
     "sed 's|name=\"tool_tip\" type=\"sphere\" contype=\"1\" size=\"0.03\"|"
     "name=\"tool_tip\" type=\"box\" contype=\"1\" size=\"0.03 0.03 0.03\"|' "
     f"$SRC/models/scene.xml > box.xml && $MM run {HOLD} --set robot.scene=$PWD/box.xml --out o",
     2, "tool_tip.*not a sphere", leaves=("box.xml",))

# tuning and scenario fragments: budgets, ranges and fragments from a stranger
for name, args, why in [("budget_huge", "--budget 99999999999", "--budget"),
                        ("budget_negative", "--budget -5", "--budget"),
                        ("range_nan", "--budget 200 --range 'task.K_f[1]=nan:5'", "finite numbers"),
                        ("range_inf", "--budget 200 --range 'task.K_f[1]=1:inf'", "finite numbers"),
                        ("range_unknown", "--budget 200 --range '../x=1:2'", "no dimension"),
                        ("range_refused_by_the_field",
                         "--budget 200 --range 'task_control.K_d[0,1,2]=1:1e9'", "does not load"),
                        ("penalty_nan", "--budget 200 --penalty nan", "--penalty"),
                        ("seeds_huge", "--budget 200 --train-seeds 100000", "--train-seeds")]:
    case(f"tune_{name}", f"$MM tune C4 {args} --out o", 2, why)
case("tune_scenario_fifo", "$MM tune C4 --budget 200 --scenario fifo --out o", 2, "fifo",
     setup=FIFO, leaves=("fifo",))
DEEP = ("$PY -c \"print(''.join('  ' * i + 'k:\\n' for i in range(300)) + '  ' * 300 + 'x: 1')\""
        " > deep.yaml")
for name, path, setup, made, why in [("dev_zero", "/dev/zero", "", (), "/dev/zero"),
                                     ("fifo", "fifo", FIFO, ("fifo",), "fifo"),
                                     ("big", "big", BIG, ("big",), "big"),
                                     ("deep", "deep.yaml", DEEP, ("deep.yaml",), "deep"),
                                     ("folder", "victim", "", (), "victim")]:
    case(f"with_{name}", f"$MM run {HOLD} --with {path} --out o", 2, why, setup=setup,
         leaves=made)
    case(f"variant_{name}", f"$MM ablation {HOLD} --controllers joint_pd --variant v={path} --out o",
         2, why, setup=setup, leaves=made)
FRAGMENT = "printf 'task_control:\\n  K_d: [1, 1, 1, 1, 1, 1]\\n' > f.yaml"
case("variant_names_no_controller", f"$MM ablation {HOLD} --variant v=f.yaml --out o", 2,
     "names no control.controller", setup=FRAGMENT, leaves=("f.yaml",))
case("variant_unknown_controller", f"$MM ablation {HOLD} --variant v=f.yaml --out o", 2, "C9",
     setup="printf 'control:\\n  controller: C9\\n' > f.yaml", leaves=("f.yaml",))
case("variant_label_is_a_path", f"$MM ablation {HOLD} --variant ../x=f.yaml --out o", 2,
     "safe name", setup=FRAGMENT, leaves=("f.yaml",))
case("variant_label_takes_an_id", f"$MM ablation {HOLD} --variant C1=f.yaml --out o", 2,
     "names a controller or variant already", setup=FRAGMENT, leaves=("f.yaml",))
case("with_value_nan", f"$MM run {HOLD} --with f.yaml --out o", 2, "K_d",
     setup="printf 'task_control:\\n  K_d: [.nan, 1, 1, 1, 1, 1]\\n' > f.yaml", leaves=("f.yaml",))
