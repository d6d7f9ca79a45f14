#!/usr/bin/env bash
# Mutation check: applies each small bug of the list below, one at a time, to a copy of the
# committed tree (HEAD), builds it incrementally and runs the test suite without the golden tests
# (the committed reduced reference and the paper's tables, which catch any change of a number);
# then reports, per mutation, which tests failed. A mutation that no test catches fails the
# script. Not in CI: about 45 s per mutation on 2 cores after a 6-minute build of the copy
# (docs/testing.md has the report).
#
#   scripts/mutation_check.sh [WORKDIR] [REPORT]   (default build-mutation/, WORKDIR/report.md)
#   MUTATIONS="3 7" scripts/mutation_check.sh      (only those of the list, by number)
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(realpath -m "${1:-build-mutation}")
report=${2:-$work/report.md}
golden='AblationTest.ReproducesTheCommittedReducedReference|paper_tables'

# file | text (exactly once in the file) | replacement | the bug
mutations=$(cat <<'EOF'
controllers/task_impedance.cc|K_f * (t.f_e - f_e_d)|(-K_f) * (t.f_e - f_e_d)|sign of the force term K_f (f_e - f_e,d) flipped
src/sim/wall_contact.cc|wall_.damping * state_.penetration_rate|0.5 * wall_.damping * state_.penetration_rate|wall damping halved
src/metrics/metrics.cc|w.force = Over({{task.contact_start, task.release_start}});|w.force = Over({{task.contact_start, 1e300}});|the wipe/force window never closes
src/metrics/metrics.cc|if (t >= a && t < b) return true;|if (t >= a && t <= b) return true;|every window takes one extra sample, at its end
controllers/task_impedance.cc|const Vector6 qd = state.qd;|const Eigen::VectorXd qd = state.qd;|a heap Eigen::VectorXd in Update
controllers/task_impedance.cc|t.J_dot = B_dot * J_A + B * J_A_dot;|t.J_dot = B * J_A_dot;|the B_dot J_A term of C1/C2's J_dot dropped
controllers/task_impedance.cc|t.mu_c_hat = config_.G_f1_factor * s_gf1_.Step(t.M0 * v) + gf1_.Step(t.C0 * v);|t.mu_c_hat = 2.0 * (config_.G_f1_factor * s_gf1_.Step(t.M0 * v) + gf1_.Step(t.C0 * v));|C1's coupling feedforward doubled
controllers/task_impedance.cc|t.f_fb = jinv_.transpose() * tau - t.f_ff;|t.f_fb = t.f - t.f_ff;|the UDE fed the wrench before the torque limits (wind-up)
controllers/task_impedance.cc|t.f_e.head<3>() = -(f_flange + weight);|t.f_e.head<3>() = -(f_flange - weight);|the tool's weight added with the wrong sign
controllers/task_impedance.cc|(R_FT * context_.p_TS).cross(f_flange)|f_flange.cross(R_FT * context_.p_TS)|the sensor's lever arm crossed the wrong way
controllers/filters.cc|const double c = 2.0 / period;|const double c = 1.0 / period;|Tustin with 1/T for 2/T
controllers/filters.cc|divisor *= scale;|divisor /= scale;|a bandwidth scale that divides the bandwidth
src/model/coupling.cc|out.d.head<3>() = w_IB.cross(out.p_BT_I);|out.d.head<3>() = out.p_BT_I.cross(w_IB);|the base rotation's term d = w x P with its sign flipped
src/sim/wall_contact.cc|state_.friction = -wall_.friction|state_.friction = wall_.friction|wall friction along the sliding velocity
src/sim/task_reference.cc|out.f(1) = fade * level;|out.f(1) = level;|the desired force never fades out over the release
src/sim/plant_io.cc|return sigma > 0.0 ? sigma * normal_(rng_) : 0.0;|return sigma > 0.0 ? 2.0 * sigma * normal_(rng_) : 0.0;|sensor noise twice its sigma
src/sim/base_command.cc|v(axis) += m.random_rms[axis] * scale * sum;|v(axis) += 0.5 * m.random_rms[axis] * scale * sum;|random base motion at half its RMS
src/metrics/metrics.cc|std::sqrt(x.sum_sq / x.n)|std::sqrt(x.sum_sq / (x.n + 1))|RMS over one sample more than it has
src/metrics/metrics.cc|if (h.speed_ratio > 1.0) {|if (h.speed_ratio > 2.0) {|joint speed allowed to twice its rating
src/batch/table.cc|c.ci95 = T975(c.n - 1) * c.std / std::sqrt(c.n);|c.ci95 = 1.96 * c.std / std::sqrt(c.n);|a normal 95 % interval in place of Student's t
src/batch/table.cc|/ std::abs(baseline);|/ std::abs(value);|improvement relative to the controller, not the baseline
src/batch/claims.cc|gain > 80.0|gain > 70.0|claim (b) at 70 % in place of 80 %
src/batch/sweep.cc|r.seed = DeriveSeed(s.seed, s.axes, values, k);|r.seed = DeriveSeed(s.seed, s.axes, values, 0);|every seed of a sweep point the same
src/robot_import/mjcf_writer.cc|Numbers({j.axis.x, j.axis.y, j.axis.z})|Numbers({-j.axis.x, -j.axis.y, -j.axis.z})|imported joint axes reversed
controllers/task_impedance.cc|ref.V.head<3>() - state.base.V_IB.head<3>() - w.cross(rho)|ref.V.head<3>() - w.cross(rho)|C3/C4's reference twist blind to the base's velocity
src/model/base_reaction.cc|tau_c = s.moving.data.tail(n) - s.still.data.tail(n);|tau_c = s.moving.data.tail(n);|the arm's own velocity products left in the base's reaction
src/model/base_reaction.cc|s.qdd(1) = base.A_IB(1);|s.qdd(1) = 0.0;|the base's lateral acceleration left out of its reaction
EOF
)

rm -rf "$work/src"
mkdir -p "$work/src"
git archive HEAD | tar -x -C "$work/src"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
echo "mutation_check: building the unmutated copy" >&2
cmake --build "$work/build" -j "$(nproc)" >/dev/null
ctest --test-dir "$work/build" -j "$(nproc)" -E "$golden" --timeout 300 >/dev/null ||
  { echo "mutation_check: the unmutated copy fails its tests" >&2; exit 1; }

{
  echo "| # | bug applied | file | caught by |"
  echo "|---|---|---|---|"
} >"$report"
missed=0 n=0 start=$SECONDS
while IFS='|' read -r file text replacement what; do
  n=$((n + 1))
  [[ -z "${MUTATIONS:-}" || " $MUTATIONS " == *" $n "* ]] || continue
  target="$work/src/$file"
  cp "$target" "$target.orig"
  /usr/bin/python3 - "$target" "$text" "$replacement" <<'PY'
import sys
path, text, replacement = sys.argv[1:]
source = open(path).read()
if source.count(text) != 1:
    sys.exit(f"mutation_check: {path}: the text {text!r} is there {source.count(text)} times, not once")
open(path, "w").write(source.replace(text, replacement))
PY
  t0=$SECONDS
  if ! cmake --build "$work/build" -j "$(nproc)" >"$work/build.log" 2>&1 </dev/null; then
    caught="(does not build)"
  else
    ctest --test-dir "$work/build" -j "$(nproc)" -E "$golden" --timeout 300 >"$work/ctest.log" 2>&1 </dev/null || true
    caught=$(sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (\(Failed\|Timeout\|SEGFAULT\|Subprocess aborted\|Exception\).*/\1/p' \
      "$work/ctest.log" | sed 's/  # GetParam() = .*//' | paste -sd, - | sed 's/,/, /g')
  fi
  mv "$target.orig" "$target"
  touch "$target"
  if [[ -z "$caught" || "$caught" == "(does not build)" ]]; then
    missed=$((missed + 1))
    caught="**nothing**${caught:+ $caught}"
  fi
  echo "| $n | $what | \`$file\` | $caught |" >>"$report"
  echo "mutation_check: $n ($what): $caught ($((SECONDS - t0)) s)" >&2
done <<<"$mutations"
cmake --build "$work/build" -j "$(nproc)" >/dev/null  # back to the unmutated build
echo "mutation_check: $missed not caught; $((SECONDS - start)) s for the mutations; report $report" >&2
[[ $missed -eq 0 ]]
