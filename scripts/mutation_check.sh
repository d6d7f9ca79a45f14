#!/usr/bin/env bash
# Mutation check: applies small bugs of the list below, one at a time, builds incrementally and
# runs tests; a mutation that no test catches fails the script. Each bug names the focused tests
# that must catch it (the golden tests, the committed reduced reference and the paper's tables,
# catch any change of a number and never count). Three modes:
#
#   scripts/mutation_check.sh [WORKDIR] [REPORT]   every mutation (or MUTATIONS="3 7", by number),
#       on a copy of the committed tree (HEAD) built in WORKDIR (default build-mutation/), each
#       against the whole suite less the golden tests; REPORT (default WORKDIR/report.md) lists
#       the tests that caught each, and a mutation whose focused tests did not catch it fails as
#       one that nothing caught. About 6 minutes for the copy's first build on 2 cores, then
#       45 s to 3 minutes per mutation (docs/testing.md).
#   scripts/mutation_check.sh --check-list   that each text is in its file exactly once (ctest
#       runs it: a change to the code that leaves a mutation stale fails the suite).
#   scripts/mutation_check.sh --sample N [BUILD]   N mutations drawn from HEAD's commit hash (the
#       same commit draws the same ones), applied in place to this checkout and built in its
#       build folder BUILD (default build/, built already), each against its focused tests only;
#       every mutated file is put back (also on an error or a signal) and BUILD rebuilt as it
#       was. What CI runs: a few minutes (docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
# left out of every run: the golden tests, and the check of this list (a mutation makes it stale)
golden='AblationTest.ReproducesTheCommittedReducedReference|paper_tables|mutation_list'

# file | text (exactly once in the file) | replacement | focused tests (ctest name prefixes,
# space-separated), of which one must fail | the bug
mutations=$(cat <<'EOF'
controllers/task_impedance.cc|K_f * (t.f_e - f_e_d)|(-K_f) * (t.f_e - f_e_d)|TaskImpedanceTest.EveryControllerPressesTheWallToItsImpedanceEquilibrium TaskTermsTest.|sign of the force term K_f (f_e - f_e,d) flipped
src/sim/wall_contact.cc|wall_.damping * rate|0.5 * wall_.damping * rate|WallLawTest. Links/LinkWallTest.|wall damping halved
src/metrics/metrics.cc|w.force = Over({{task.contact_start, task.release_start}});|w.force = Over({{task.contact_start, 1e300}});|MetricsTest.KnownErrorsInEachWindowWithItsEdges|the wipe/force window never closes
src/metrics/metrics.cc|if (t >= a && t < b) return true;|if (t >= a && t <= b) return true;|MetricsTest.KnownErrorsInEachWindowWithItsEdges|every window takes one extra sample, at its end
controllers/task_space.h|  Eigen::Matrix<double, N, 1> qd, G_q;|  Eigen::VectorXd qd, G_q;|ControllerUpdateTest.NoRegisteredControllerAllocates|a heap Eigen::VectorXd in Update
src/robot_import/pose_solver.cc|        e + kp_inv.asDiagonal() *|        e - kp_inv.asDiagonal() *|PoseSolverTest.ASevenJointArmRestsWhereNoSelfMotionBringsItNearerItsStart|a redundant arm's rest point solved with the pose's correction turned against its start
src/robot_import/pose_solver.cc|    for (int j = i + 1; j < J.cols(); ++j) {|    for (int j = J.cols(); j < J.cols(); ++j) {|PoseSolverTest.TheDistanceFromASingularitySeesTwoJointAxesInLine|the distance from a singularity blind to two joint axes in line
src/robot_import/task_layout.cc|        for (double dy : {excursion, -excursion}) {|        for (double dy : {0.0}) {|PublicArmMount.Ur3IsMountedOnARiserFoundByTheImport|the links' clearance blind to the random changes' excursion of the base
src/robot_import/mount_search.cc|    if (Good(*layout)) break;|    if (false && Good(*layout)) break;|MountArmTest.|the mount search goes past the first good mount
src/robot_import/urdf_tree.cc|  if (finger_z < 0.0) arm.tool_side = -1;|  if (finger_z > 0.0) arm.tool_side = -1;|ImportHoldTest.AHandAlongItsLinksMinusZHoldsTheToolWhereTheUprightHandDoes HandImport.|the tool held on the side of a hand's link away from its fingers
controllers/task_impedance.cc|t.J_dot = B_dot * J_A + B * J_A_dot;|t.J_dot = B * J_A_dot;|TaskTermsTest.|the B_dot J_A term of C1/C2's J_dot dropped
controllers/task_impedance.cc|: Vector6(config_.G_f1_factor * s_gf1_.Step(t.M0 * v) + gf1_.Step(t.C0 * v));|: Vector6(2.0 * (config_.G_f1_factor * s_gf1_.Step(t.M0 * v) + gf1_.Step(t.C0 * v)));|TaskTermsTest.|C1's coupling feedforward doubled
controllers/task_impedance.cc|t.f_fb = jinv.transpose() * tau - t.f_ff;|t.f_fb = t.f - t.f_ff;|TaskTermsTest.TheUdeSeesTheWrenchThatTheLimitedTorquesApply|the UDE fed the wrench before the torque limits (wind-up)
controllers/task_space.cc|f_e.head<3>() = -(f_flange + weight);|f_e.head<3>() = -(f_flange - weight);|TaskTermsTest.|the tool's weight added with the wrong sign
controllers/task_space.cc|(R_FT * p_TS).cross(f_flange)|f_flange.cross(R_FT * p_TS)|TaskTermsTest.|the sensor's lever arm crossed the wrong way
controllers/filters.cc|const double c = 2.0 / period;|const double c = 1.0 / period;|DiscreteFilterTest.|Tustin with 1/T for 2/T
controllers/filters.cc|divisor *= scale;|divisor /= scale;|FrequencyScaledTest.MovesEveryPoleAndZeroByTheScale|a bandwidth scale that divides the bandwidth
src/model/coupling.cc|out.d.head<3>() = w_IB.cross(out.p_BT_I);|out.d.head<3>() = out.p_BT_I.cross(w_IB);|CouplingTest.ToolTwistEqualsMujocoWhileTheBaseMoves|the base rotation's term d = w x P with its sign flipped
src/sim/wall_contact.cc|friction = -wall_.friction|friction = wall_.friction|WallContactTest.SlidingFrictionIsMuTimesTheNormalForce WallLawTest.|wall friction along the sliding velocity
src/sim/task_reference.cc|out.f(1) = fade * level;|out.f(1) = level;|TaskReferenceTest.ForceRampsAndReleaseFadeHitTheirTimes|the desired force never fades out over the release
src/sensors/error_channel.h|return sigma > 0.0 ? sigma * normal(engine) : 0.0;|return sigma > 0.0 ? 2.0 * sigma * normal(engine) : 0.0;|SensorNoiseTest.EachChannelHasItsStatedSigmaAndIsWhiteAndIndependent|sensor noise twice its sigma
src/sim/base_command.cc|v(axis) += m.random_rms[axis] * scale * sum;|v(axis) += 0.5 * m.random_rms[axis] * scale * sum;|BaseMotionTest.EachAxisHasTheStatedRmsOverSeeds|random base motion at half its RMS
src/metrics/metrics.cc|std::sqrt(x.sum_sq / x.n)|std::sqrt(x.sum_sq / (x.n + 1))|MetricsTest.KnownErrorsInEachWindowWithItsEdges|RMS over one sample more than it has
src/metrics/metrics.cc|if (h.speed_ratio > 1.0) {|if (h.speed_ratio > 2.0) {|MetricsTest.HealthChecksMakeARunDegradedWithItsReasons|joint speed allowed to twice its rating
src/batch/table.cc|c.ci95 = StudentTQuantile(0.975, c.n - 1) * c.std / std::sqrt(c.n);|c.ci95 = 1.96 * c.std / std::sqrt(c.n);|TableTest.MeansImprovementsAndStatistics|a normal 95 % interval in place of Student's t
src/batch/table.cc|/ std::abs(baseline);|/ std::abs(value);|TableTest.MeansImprovementsAndStatistics|improvement relative to the controller, not the baseline
src/batch/claims.cc|gain > 80.0|gain > 70.0|ClaimsTest.TheEightyPercentThresholdOfClaimB|claim (b) at 70 % in place of 80 %
src/batch/sweep.cc|r.seed = DeriveSeed(s.seed, s.axes, r.values, r.seed_index);|r.seed = DeriveSeed(s.seed, s.axes, r.values, 1);|SweepFile.RunListAndSeedsAreDeterministicAndIndependent|every seed of a sweep point the same
src/robot_import/mjcf_writer.cc|Numbers({j.axis.x, j.axis.y, j.axis.z})|Numbers({-j.axis.x, -j.axis.y, -j.axis.z})|SmallRobotImport.KinematicsAndInertiaEqualTheUrdfs|imported joint axes reversed
controllers/task_space.cc|ref.V.head<3>() - base.V_IB.head<3>() - w.cross(rho)|ref.V.head<3>() - w.cross(rho)|TaskImpedanceTest.TheFixedBaseControllersTrackAReferenceMovingWithTheBaseWithoutBias TaskTermsTest.|C3/C4's reference twist blind to the base's velocity
src/model/base_reaction.cc|tau_c = s.moving.data.tail(n) - s.still.data.tail(n);|tau_c = s.moving.data.tail(n);|BaseReactionTest.TheReactionTorqueIsMujocosArmBaseInertiaAndVelocityProducts|the arm's own velocity products left in the base's reaction
src/model/base_reaction.cc|s.qdd.data.head<3>() = base.A_IB.head<3>() - tilt_gravity;|s.qdd.data.head<3>() = Eigen::Vector3d(base.A_IB(0), 0.0, base.A_IB(2)) - tilt_gravity;|BaseReactionTest.TheReactionTorqueIsMujocosArmBaseInertiaAndVelocityProducts|the base's lateral acceleration left out of its reaction
controllers/task_impedance.cc|base.A_IB.head<2>() = (state.base.X_IB.linear() * state.imu_accel).head<2>();|base.A_IB.head<2>() = (state.base.X_IB.linear().transpose() * state.imu_accel).head<2>();|TaskTermsTest.C1FullReadsTheBaseImuInTheRightFrames|C1_full's IMU acceleration turned by the base's rotation transposed
controllers/task_impedance.cc|if (imu_) V(5) = state.imu_gyro.z();|if (imu_) V(5) = state.base.V_IB(5);|TaskTermsTest.C1FullReadsTheBaseImuInTheRightFrames|C1_full's yaw rate from the odometry though it reads the IMU
controllers/task_impedance.cc|const Eigen::AngleAxisd e_r(R_FT * R_d.transpose());|const Eigen::AngleAxisd e_r(R_d.transpose() * R_FT);|TaskTermsTest.EveryTermEqualsTheOneFormedFromMujoco|the orientation error in the tool's frame, not in F
controllers/task_impedance.cc|t.f_ff = t.C0 * xd_d + t.G0 - t.f_e;|t.f_ff = t.C0 * xd_d + t.G0;|TaskTermsTest.EveryTermEqualsTheOneFormedFromMujoco|the measured contact wrench not fed forward
controllers/task_impedance.cc|        gf2_.Step(t.f_fb);|        -gf2_.Step(t.f_fb);|TaskTermsTest.EveryTermEqualsTheOneFormedFromMujoco|the UDE's estimate with its feedback term's sign flipped
controllers/task_impedance.cc|const Matrix6 K_f = B_FI * ref.K_f.asDiagonal() * B_FI.transpose();|const Matrix6 K_f = B_FI.transpose() * ref.K_f.asDiagonal() * B_FI;|TaskTermsTest.EveryTermEqualsTheOneFormedFromMujoco|C3/C4's force gains turned the wrong way into the mount frame
controllers/filters.cc|state_[i] = state_[i + 1] + b_[i + 1] * u - a_[i + 1] * y;|state_[i] = state_[i + 1] + b_[i + 1] * u + a_[i + 1] * y;|DiscreteFilterTest.|a filter's feedback with its sign flipped
controllers/filters.cc|M(0, n) = period;  // B = e_0|M(0, n) = 1.0;  // B = e_0|DiscreteFilterTest.ZeroOrderHoldStepResponseIsExactAtTheSamples|the zero-order hold's input integrated over 1 s, not the period
src/model/kdl_at_pose.cc|C.col(j) = 0.25 * (h_plus_ - h_minus_);|C.col(j) = 0.5 * (h_plus_ - h_minus_);|NominalModelTest.|the Coriolis matrix's polarisation at twice its value
src/model/kdl_at_pose.cc|column += PartialHybrid(J, j, i) * qd(j);|column += PartialHybrid(J, i, j) * qd(j);|NominalModelTest.|J_dot from the transposed partial derivatives
src/model/nominal_model.cc|out.M(i, i) += armature[i];|out.M(i, i) += 2.0 * armature[i];|Ur5eImport.MujocoModelMatchesTheNominalMassMatrixAndJacobian|the rotor inertia counted twice in M
src/model/base_reaction.cc|TurnRates(a, b, base.A_IB.tail<3>() - w1.cross(w2)|TurnRates(a, b, Eigen::Vector3d(base.A_IB(3), base.A_IB(4), 0.0) - w1.cross(w2)|BaseReactionTest.TheReactionTorqueIsMujocosArmBaseInertiaAndVelocityProducts|the base's yaw acceleration left out of its reaction
src/model/base_reaction.cc|v_b_dot.head<3>() = base.A_IB.head<3>() + alpha.cross(P) + w.cross(P_dot);|v_b_dot.head<3>() = base.A_IB.head<3>() + alpha.cross(P);|TaskTermsTest.EveryTermEqualsTheOneFormedFromMujoco|the base's share of the tool's acceleration without w x P_dot
src/model/coupling.cc|out.J_hat.bottomRows<3>().noalias() = R_IA * nominal.J.bottomRows<3>();|out.J_hat.bottomRows<3>().noalias() = nominal.J.bottomRows<3>();|CouplingTest.ToolTwistEqualsMujocoWhileTheBaseMoves|the Jacobian's angular rows left in the mount frame
src/metrics/metrics.cc|settling.emplace_back(t, t + task.force_ramp + m.settling_time);|settling.emplace_back(t, t + m.settling_time);|MetricsTest.EveryWindowStartsAndEndsWhereTheTimelineSays|a settling window after a force step that forgets the ramp before it
src/metrics/metrics.cc|if (end > begin) steady.emplace_back(end - m.steady_fraction * (end - begin), end);|if (end > begin) steady.emplace_back(begin, begin + m.steady_fraction * (end - begin));|MetricsTest.EveryWindowStartsAndEndsWhereTheTimelineSays|the SSE window at the start of each segment, not its end
src/metrics/metrics.cc|w.final = Over({{task.release_end, s.duration}});|w.final = Over({{task.release_start, s.duration}});|MetricsTest.EveryWindowStartsAndEndsWhereTheTimelineSays|the final window from the release's start
src/metrics/metrics.cc|w.hold = Over({{s.duration - m.final_window, s.duration}});|w.hold = Over({{s.duration - m.final_window - s.output.record_period, s.duration}});|MetricsTest.EveryWindowStartsAndEndsWhereTheTimelineSays|the hold window one row longer
src/metrics/metrics.cc|w.drive = Over({{s.base.motion.start_time, s.duration}});|w.drive = Over({{0.0, s.duration}});|MetricsTest.EveryWindowStartsAndEndsWhereTheTimelineSays|the drive window from t = 0, not the base's start
src/metrics/metrics.cc|off_wall += r.at(i, force) <= 0.0;|off_wall += r.at(i, force) < 0.0;|MetricsTest.HealthChecksMakeARunDegradedWithItsReasons|a row without force not counted as off the wall
src/batch/paired.cc|p.a_better += d < 0.0;|p.a_better += d <= 0.0;|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|ties counted as seeds on which A is better
src/batch/table.cc|return m.status.stopped() ? Metric() : ForceMetric(m, metric);|return m.status.diverged() ? Metric() : ForceMetric(m, metric);|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|a seed on which A's controller failed paired as if A had finished
src/batch/paired.cc|p.diverged_b += run_b.metrics.status.stopped();|p.diverged_b += run_a->metrics.status.stopped();|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|B's diverged seeds counted from A's
src/batch/paired.cc|p.sign_p = SignTestP(p.a_better, p.a_better + p.b_better);|p.sign_p = SignTestP(p.a_better, p.seeds);|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|the ties kept in the sign test's trials
src/batch/paired.cc|sum_b += *vb;|sum_b += *va;|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|B's mean over A's values
src/stats/distributions.cc|2.0 * boost::math::cdf(b, std::min(k, n - k))|2.0 * boost::math::cdf(b, std::min(k, n - k) - 1)|Distributions.AgreeWithScipy|the sign test's tail without its last term
src/batch/table.cc|++counts.missing;|++counts.diverged;|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|a cell's null metric counted as a diverged run
src/batch/table.cc|if (r.metrics.status.stopped()) {|if (r.metrics.status.diverged()) {|PairedTest.TiesMissingAndDivergedSeedsCountedByHand|a failed run averaged in its cell
src/batch/table.cc|c.std = std::sqrt(ss / (c.n - 1));|c.std = std::sqrt(ss / c.n);|TableTest.MeansImprovementsAndStatistics|the population's standard deviation for the sample's
src/stats/distributions.cc|return boost::math::cdf(boost::math::complement(t, critical)) + boost::math::cdf(t, -critical);|return boost::math::cdf(boost::math::complement(t, critical));|Distributions.AgreeWithScipy|a paired t-test's power without its lower tail
src/batch/claims.cc|std::min_element(ranking.begin(), ranking.end())->second == "C1";|std::max_element(ranking.begin(), ranking.end())->second == "C1";|ClaimsTest.ThePapersOwnTableAndEachClaimFailing|claim (c) asking C1 to be the highest
src/batch/sweep.cc|r.seed_index = static_cast<int>(index % s.seeds) + 1;|r.seed_index = static_cast<int>(index % s.seeds);|SweepFile.RunListAndSeedsAreDeterministicAndIndependent|a sweep's seed indices from 0
src/sim/episode.cc|steps(std::lround(s.duration / s.physics.timestep)),|steps(std::lround(s.duration / s.physics.timestep) + 1),|HoldTest.TheArmHoldsItsPose|an episode one physics step longer than its duration
src/sim/episode.cc|if (record && step % record_every == 0) {|if (record && step % record_every == 1) {|HoldTest.TheArmHoldsItsPose|each row recorded one physics step late
src/robot_import/rigid_body.cc|r.inertia = X_GF.linear() * a.inertia * X_GF.linear().transpose();|r.inertia = X_GF.linear().transpose() * a.inertia * X_GF.linear();|ImportInertiaTest.|a lumped link's inertia turned the wrong way round
src/robot_import/rigid_body.cc|r.inertia = X.linear() * I * X.linear().transpose();|r.inertia = X.linear().transpose() * I * X.linear();|ImportInertiaTest.|a link's inertial frame turned the wrong way round
src/robot_import/rigid_body.cc|d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()|d.squaredNorm() * Eigen::Matrix3d::Identity() + d * d.transpose()|ImportInertiaTest.|the parallel-axis term with the wrong sign
src/robot_import/rigid_body.cc|X.translate(q * axis);|X.pretranslate(q * axis);|ImportInertiaTest.|a lumped prismatic joint sliding along its parent's axes
src/robot_import/urdf_tree.cc|q = std::clamp(q, joint.limits->lower, joint.limits->upper);|q = std::min(q, joint.limits->upper);|ImportInertiaTest.|a lumped joint's default position below its lower limit
src/report/parts.cc|const std::string name = EscapeHtml(Relative(png, dir));|const std::string name = Relative(png, dir);|Report.HostileNamesOfAnAblation|a figure's name unescaped in its alt attribute and caption
src/report/report.cc|return "<img class=\"inline\" alt=\"" + EscapeHtml(alt) + "\" src=\"" +|return "<img class=\"inline\" alt=\"" + alt + "\" src=\"" +|Report.HostileNamesOfAnAblation|an inline image's alt attribute unescaped
src/report/report.cc|for (const std::string& item : items) html += "<li>" + EscapeHtml(item) + "</li>\n";|for (const std::string& item : items) html += "<li>" + item + "</li>\n";|Report.HostileNamesOfAnAblation|a folder inside's name unescaped
src/report/parts.cc|"</th><td>" + EscapeHtml(value) + "</td></tr>\n";|"</th><td>" + value + "</td></tr>\n";|Report.HostileNamesOf|a key-value table's values unescaped
src/report/parts.cc|"<figcaption>" + EscapeHtml(name) + "</figcaption></figure>\n";|"<figcaption>" + name + "</figcaption></figure>\n";|Report.HostileNamesOfAnAblation|a video's caption unescaped
src/report/html.cc|out += "&quot;";|out += "\"";|Html.EscapesAndEncodes Report.HostileNamesOf|double quotes left as they are in escaped text
src/report/parts.cc|html += "<h3>" + EscapeHtml(csv.filename().string()) + "</h3>\n" +|html += "<h3>" + csv.filename().string() + "</h3>\n" +|Report.HostileNamesOfASweep|a CSV table's file name unescaped
src/metrics/metrics.cc|Intervals settling{{task.contact_start, task.contact_start + task.force_ramp + m.settling_time}};|Intervals settling{{task.contact_start, task.contact_start + m.settling_time}};|MetricsTest.EveryWindowStartsAndEndsWhereTheTimelineSays|the settling after contact start that forgets the force's ramp
src/stats/distributions.cc|const long r2 = long(i + 1 + j + 1);|const long r2 = long(2 * (i + 1));|Distributions.WilcoxonWithTies|tied magnitudes given the lowest of their ranks
src/tune/objective.cc|sum += rmse + options.penalty;|sum += rmse;|TuneObjective.CountsEveryRunWithItsPenalty|a degraded run scored without its penalty
src/tune/search_space.cc|return std::clamp(std::strtod(text, nullptr), t.lo, t.hi);|return x;|TuneSpace.MapsTheUnitCubeToRoundedValues|a searched value unrounded: tuned.yaml would not hold what was run
src/stats/distributions.cc|running = std::max(running, std::min(1.0, double(m - i) * p[order[i]]));|running = std::max(running, std::min(1.0, double(m) * p[order[i]]));|Distributions.HolmAdjusts|Bonferroni's adjustment in place of Holm's
src/batch/paired.cc|p.ranked = 2 * p.finished_a >= p.seeds && 2 * p.finished_b >= p.seeds;|p.ranked = p.finished_a > 0 && p.finished_b > 0;|PairedTest.ACellOfSurvivorsIsNotRanked|a comparison ranked on one controller's survivors
src/batch/paired.cc|const double d = va && vb ? *va - *vb : va ? -INFINITY : vb ? INFINITY : 0.0;|const double d = va && vb ? *va - *vb : va ? INFINITY : vb ? -INFINITY : 0.0;|PairedTest.TheDifferencesAreThoseComputedByHand|a failed run counted as the better one
src/robot_import/fitted_gains.cc|2.0 * kTaskDampingRatio * std::sqrt(K * lambda[i])|2.0 * 0.024 * std::sqrt(K * lambda[i])|FitTaskGains.|the imported arm's task-space damping at the paper's ratio 0.024, not 1/sqrt(2)
src/robot_import/urdf_tree.cc|    if (child->name == kFlangeFrame) return child.get();|    if (false) return child.get();|PublicArmTool.Ur10TakesItsFlangeFrameTool0AndPointsTheToolAlongItsLastJoint|the flange frame tool0 not taken as the tool link
src/robot_import/task_layout.cc|      if (turned >= lower(i) && turned <= upper(i)) q(i) = turned;|      if (false) q(i) = turned;|PublicArmTask.Ur3StartsItsAnglesInTheMiddleOfTheirLimits|a start's angles left where the solver put them, not the turn nearest the middle of the limits
EOF
)

# applies a mutation (text -> replacement, in FILE under ROOT); fails when the text is not
# there exactly once (the list is stale)
apply() {  # ROOT FILE TEXT REPLACEMENT
  /usr/bin/python3 - "$1/$2" "$3" "$4" <<'PY'
import sys
path, text, replacement = sys.argv[1:]
source = open(path).read()
if source.count(text) != 1:
    sys.exit(f"mutation_check: {path}: the text {text!r} is there {source.count(text)} times, not once")
open(path, "w").write(source.replace(text, replacement))
PY
}

# the ctest regex of a mutation's focused tests (name prefixes)
focused_regex() {
  local regex="" prefix
  for prefix in $1; do regex+="${regex:+|}^${prefix//./\\.}"; done
  echo "$regex"
}

# the tests that failed in a ctest log, comma-separated
failed_tests() {
  sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (\(Failed\|Timeout\|SEGFAULT\|Subprocess aborted\|Exception\).*/\1/p' \
    "$1" | sed 's/  # GetParam() = .*//' | paste -sd, - | sed 's/,/, /g'
}

count=$(grep -c . <<<"$mutations")

# the build targets that tests matching a regex run: their executables in BUILD, and mmbench
# (tests run it)
targets() {  # BUILD REGEX
  {
    echo mmbench
    ctest --test-dir "$1" -N -V -R "$2" | sed -n "s|.*Test command: \($1/[^ ]*\).*|\1|p" |
      xargs -r -n1 basename
  } | sort -u
}

if [[ "${1:-}" == "--check-list" ]]; then
  # every text there exactly once in this checkout, without building (a ctest test)
  stale=0
  while IFS='|' read -r file text replacement tests what; do
    if ! /usr/bin/python3 -c "import sys; sys.exit(open(sys.argv[1]).read().count(sys.argv[2]) != 1)" \
      "$file" "$text" 2>/dev/null; then
      echo "mutation_check: $file: the text of \"$what\" is not there exactly once" >&2
      stale=$((stale + 1))
    fi
  done <<<"$mutations"
  echo "mutation_check: $count mutations, $stale stale" >&2
  [[ $stale -eq 0 ]]
  exit
fi

if [[ "${1:-}" == "--sample" ]]; then
  # a sample drawn from the commit, applied in place to this checkout and its build folder
  size=${2:?"--sample needs a number"}
  build=$(realpath -m "${3:-build}")
  [[ -f "$build/CMakeCache.txt" ]] || { echo "mutation_check: $build is no build folder" >&2; exit 2; }
  commit=$(git rev-parse HEAD)
  chosen=$(/usr/bin/python3 -c "import random, sys
print(' '.join(map(str, sorted(random.Random(int(sys.argv[1][:16], 16)).sample(
    range(1, int(sys.argv[2]) + 1), int(sys.argv[3]))))))" "$commit" "$count" "$size")
  echo "mutation_check: commit ${commit:0:12} draws mutations $chosen of $count" >&2
  saved=$(mktemp -d)
  current=""
  restore() {  # the mutated file put back, newer than its mutated object
    if [[ -n "$current" ]]; then
      cp "$saved/file" "$current"
      touch "$current"
      current=""
    fi
  }
  trap 'restore; rm -rf "$saved"' EXIT
  trap 'exit 130' INT TERM
  regexes=() n=0
  while IFS='|' read -r file text replacement tests what; do
    n=$((n + 1))
    if [[ " $chosen " == *" $n "* ]]; then regexes+=("$(focused_regex "$tests")"); fi
  done <<<"$mutations"
  # the focused tests pass unmutated (a test that fails anyway would catch nothing)
  cmake --build "$build" -j "$(nproc)" >"$saved/build.log" 2>&1 ||
    { cat "$saved/build.log" >&2; echo "mutation_check: $build does not build" >&2; exit 1; }
  ctest --test-dir "$build" -j "$(nproc)" -R "$(IFS='|'; echo "${regexes[*]}")" -E "$golden" \
    --timeout 300 >"$saved/ctest.log" 2>&1 ||
    { cat "$saved/ctest.log" >&2; echo "mutation_check: the focused tests fail unmutated" >&2; exit 1; }
  missed=0 n=0 start=$SECONDS
  while IFS='|' read -r file text replacement tests what; do
    n=$((n + 1))
    [[ " $chosen " == *" $n "* ]] || continue
    t0=$SECONDS
    cp "$file" "$saved/file"
    current=$file
    apply . "$file" "$text" "$replacement"
    # shellcheck disable=SC2046  # one target a word
    if ! cmake --build "$build" -j "$(nproc)" --target $(targets "$build" "$(focused_regex "$tests")") \
      >"$saved/build.log" 2>&1 </dev/null; then
      caught="(does not build)"
    else
      ctest --test-dir "$build" -j "$(nproc)" -R "$(focused_regex "$tests")" -E "$golden" \
        --timeout 300 >"$saved/ctest.log" 2>&1 </dev/null || true
      caught=$(failed_tests "$saved/ctest.log")
    fi
    restore
    if [[ -z "$caught" || "$caught" == "(does not build)" ]]; then
      missed=$((missed + 1))
      caught="NOTHING${caught:+ $caught}"
    fi
    echo "mutation_check: $n ($what, $file): $caught ($((SECONDS - t0)) s)" >&2
  done <<<"$mutations"
  cmake --build "$build" -j "$(nproc)" >"$saved/build.log" 2>&1  # back to the unmutated build
  echo "mutation_check: $missed of $size not caught; $((SECONDS - start)) s" >&2
  [[ $missed -eq 0 ]]
  exit
fi

work=$(realpath -m "${1:-build-mutation}")
report=${2:-$work/report.md}
rm -rf "$work/src"
mkdir -p "$work/src"
git archive HEAD | tar -x -C "$work/src"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
echo "mutation_check: building the unmutated copy" >&2
cmake --build "$work/build" -j "$(nproc)" >/dev/null
ctest --test-dir "$work/build" -j "$(nproc)" -E "$golden" --timeout 300 >/dev/null ||
  { echo "mutation_check: the unmutated copy fails its tests" >&2; exit 1; }

{
  echo "| # | bug applied | file | caught by |"
  echo "|---|---|---|---|"
} >"$report"
missed=0 n=0 start=$SECONDS
while IFS='|' read -r file text replacement tests what; do
  n=$((n + 1))
  [[ -z "${MUTATIONS:-}" || " $MUTATIONS " == *" $n "* ]] || continue
  target="$work/src/$file"
  cp "$target" "$target.orig"
  apply "$work/src" "$file" "$text" "$replacement"
  t0=$SECONDS
  if ! cmake --build "$work/build" -j "$(nproc)" >"$work/build.log" 2>&1 </dev/null; then
    caught="(does not build)"
  else
    ctest --test-dir "$work/build" -j "$(nproc)" -E "$golden" --timeout 300 >"$work/ctest.log" 2>&1 </dev/null || true
    caught=$(failed_tests "$work/ctest.log")
  fi
  mv "$target.orig" "$target"
  touch "$target"
  if [[ -z "$caught" || "$caught" == "(does not build)" ]]; then
    missed=$((missed + 1))
    caught="**nothing**${caught:+ $caught}"
  elif ! tr ',' '\n' <<<"$caught" | sed 's/^ //' | grep -Eq "$(focused_regex "$tests")"; then
    missed=$((missed + 1))
    caught="**not its focused tests ($tests)**, only $caught"
  fi
  echo "| $n | $what | \`$file\` | $caught |" >>"$report"
  echo "mutation_check: $n ($what): $caught ($((SECONDS - t0)) s)" >&2
done <<<"$mutations"
cmake --build "$work/build" -j "$(nproc)" >/dev/null  # back to the unmutated build
echo "mutation_check: $missed not caught; $((SECONDS - start)) s for the mutations; report $report" >&2
[[ $missed -eq 0 ]]
