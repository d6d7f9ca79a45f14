#!/usr/bin/env bash
# docs/cluster.md's Slurm job array and dependent merge on a real single-node Slurm: the test
# starts munged, slurmctld and slurmd with files of its own in a temporary folder (key, ports,
# state, spool, logs), runs the two bash blocks of the doc's "Slurm job array", extracted from
# the file, with only the edits the doc asks for (sweep file, number of shards, resources), and
# compares the merged summaries and tables with one undivided `mmbench sweep`, byte for byte.
# Then again with a shard cancelled mid-run and resubmitted as the doc says: it resumes, and
# the result is the same. Jobs are cancelled and the daemons stopped by their process ids at
# exit, and the folder removed; nothing is written elsewhere.
#
#   slurm_test.sh BUILD_DIR SOURCE_DIR
#
# BUILD_DIR holds mmbench. Exits 77 (ctest: skipped) when not root or when Slurm or MUNGE is
# not installed (scripts/setup.sh installs slurm-wlm and munge).
set -euo pipefail
start=$SECONDS
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
PATH=$PATH:/usr/sbin:/sbin
unset SCRATCH  # the doc's shards write to ${SCRATCH:-$PWD/out}: here the working folder's
# none of a caller's Slurm settings (run inside a job, say) reaches the commands below
for name in $(compgen -e); do
  if [[ $name =~ ^(SLURM|SBATCH|SQUEUE|SINFO|SCANCEL)_ ]]; then unset "$name"; fi
done

skip() {
  echo "slurm_test: SKIP: $*" >&2
  exit 77
}
[[ $(id -u) -eq 0 ]] || skip "not root: slurmd starts each job as its user"
missing=()
for c in munged mungekey slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$c" >/dev/null || missing+=("$c")
done
((${#missing[@]} == 0)) || skip "${missing[*]} not installed (packages slurm-wlm and munge)"

tmp=$(mktemp -d)
chmod 755 "$tmp"  # munged wants every folder above its socket searchable
export SLURM_CONF=$tmp/slurm.conf
reference=""  # the undivided sweep's process id
daemons=()    # munged, slurmctld, slurmd: their process ids
fail() {
  echo "slurm_test: FAIL: $*" >&2
  squeue -t all >&2 2>/dev/null || true
  for log in "$tmp"/*.log "$tmp"/*/logs/*.log "$tmp"/*/slurm-*.out; do
    [[ -f $log ]] && { echo "== ${log#"$tmp"/}" && tail -n 10 "$log"; } >&2
  done
  exit 1
}
alive() { kill -0 "$1" 2>/dev/null; }
stop() {  # PID: SIGTERM, SIGKILL after 10 s
  kill "$1" 2>/dev/null || return 0
  for _ in {1..50}; do
    alive "$1" || break
    sleep 0.2
  done
  kill -9 "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
}
# every job cancelled (KillWait: SIGKILL 2 s after SIGTERM), the daemons stopped in reverse
cleanup() {
  [[ -n $reference ]] && stop "$reference"
  if ((${#daemons[@]} == 3)); then
    scancel --quiet --user=root 2>/dev/null || true
    for _ in {1..50}; do
      [[ -z $(squeue -h 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do stop "${daemons[i]}"; done
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
wait_until() {  # SECONDS WHAT COMMAND...: polls COMMAND every 0.2 s
  local limit=$1 what=$2 deadline=$((SECONDS + $1))
  shift 2
  until "$@"; do
    ((SECONDS < deadline)) || fail "$what: not after $limit s"
    sleep 0.2
  done
}

# 3 grid points x 2 controllers x 4 seeds, 10 s each (about 0.2 s of wall time): a shard lasts
# long enough to be cancelled between its runs. The undivided sweep runs while Slurm starts
sweep() {  # DIR: writes the sweep file where the doc's text expects it
  mkdir -p "$1/scenarios/sweeps"
  cat >"$1/scenarios/sweeps/slurm_test.yaml" <<YAML
name: slurm_test
scenario: $source_dir/scenarios/paper/low_dynamic.yaml
controllers: [C1, C4]
seeds: 4
set: [duration=10]
axes:
  - {key: wall.stiffness, values: [1000, 3000, 10000]}
YAML
}
sweep "$tmp"
"$build_dir/mmbench" sweep "$tmp/scenarios/sweeps/slurm_test.yaml" --jobs "$(nproc)" \
  --out "$tmp/whole" >"$tmp/whole.log" 2>&1 &
reference=$!

# two consecutive ports on which nothing listens
listening() {  # PORT
  cat /proc/net/tcp /proc/net/tcp6 2>/dev/null |
    awk -v p="$(printf ':%04X' "$1")" '$4 == "0A" && substr($2, length($2) - 4) == p {f = 1}
                                       END {exit !f}'
}
for _ in {1..100}; do
  port=$((20000 + RANDOM % 30000))
  listening "$port" || listening $((port + 1)) || break
done

mkdir -m 755 "$tmp/munge"
mkdir "$tmp/state" "$tmp/spool"
mungekey --create --keyfile="$tmp/munge.key"
munged --foreground --socket="$tmp/munge/socket" --key-file="$tmp/munge.key" \
  --pid-file="$tmp/munged.pid" --seed-file="$tmp/munged.seed" >"$tmp/munged.log" 2>&1 &
daemons+=($!)
# the node as slurmd finds it (name, CPUs, sockets, cores, memory); processes tracked as a
# parent's children, no cgroups; the logs on the daemons' stderr (-D), none to syslog
node=$(slurmd -C | head -n 1)
host=$(hostname -s)
cat >"$SLURM_CONF" <<EOF
ClusterName=mmbenchtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldSyslogDebug=quiet
SlurmdSyslogDebug=quiet
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
KillWait=2
ReturnToService=2
$node NodeAddr=127.0.0.1
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
munge_up() {
  alive "${daemons[0]}" || fail "munged did not start"
  [[ -S $tmp/munge/socket ]]
}
wait_until 10 "munged's socket" munge_up
slurmctld -D >"$tmp/slurmctld.log" 2>&1 &
daemons+=($!)
slurmd -D >"$tmp/slurmd.log" 2>&1 &
daemons+=($!)
node_idle() { [[ $(sinfo -h -o %T 2>/dev/null) == idle ]]; }
wait_until 30 "the node idle" node_idle

# the fenced bash blocks of the doc's section "Slurm job array": the job script, then its
# submission with the merge
awk -v dir="$tmp" '/^## / {section = ($0 == "## Slurm job array")}
  section && /^```bash$/ {file = dir "/block" ++n; next}
  /^```$/ {file = ""}
  file {print > file}' "$source_dir/docs/cluster.md"
[[ -f $tmp/block1 && -f $tmp/block2 && ! -f $tmp/block3 ]] ||
  fail "docs/cluster.md's \"Slurm job array\" no longer has two bash blocks"
edit() {  # FILE FROM TO: every FROM replaced, of which there must be one
  local text
  text=$(<"$1")
  [[ $text == *"$2"* ]] || fail "docs/cluster.md's Slurm text has no '$2'"
  printf '%s\n' "${text//"$2"/"$3"}" >"$1"
}
# the doc's edits: the sweep (named in both blocks), 2 shards of 1 CPU
for b in block1 block2; do edit "$tmp/$b" wall_stiffness slurm_test; done
edit "$tmp/block1" --array=1-16 --array=1-2
edit "$tmp/block1" shards=16 shards=2
edit "$tmp/block1" --cpus-per-task=8 --cpus-per-task=1
edit "$tmp/block1" --mem=8G --mem=500M

# a working folder as the doc's repository, into which its text writes (logs/, out/,
# results/): the build, the sweep file, the job script
workdir() {  # NAME
  local dir=$tmp/$1
  sweep "$dir"
  ln -s "$build_dir" "$dir/build"
  cp "$tmp/block1" "$dir/sweep.sbatch"
  echo "$dir"
}
submit() {  # DIR BLOCK: runs a submission block there
  (cd "$1" && bash -e "$2") >>"$1/submit.log" 2>&1 ||
    fail "the submission failed: $(<"$1/submit.log")"
}
states() {  # FIRST: "NAME STATE" of every job from job id FIRST on, sorted
  squeue -h -t all -o '%A %j %T' | awk -v first="$1" '$1 >= first {print $2, $3}' | sort
}
last_job() { squeue -h -t all -o %A | sort -n | tail -n 1; }
# nothing pending or running, but for a merge of which a shard did not succeed
settled() {
  local queue
  queue=$(squeue -h -o '%j %T %r')
  [[ -z $queue || $queue == "wrap PENDING DependencyNeverSatisfied" ]]
}
completed() {  # WHAT FIRST: waits for the jobs; each from job id FIRST on must have completed
  wait_until 120 "$1: the jobs done" settled
  local all
  all=$(states "$2")
  if [[ -z $all ]] || grep -qv ' COMPLETED$' <<<"$all"; then
    fail "$1: not every job completed: $all"
  fi
}
same() {  # DIR WHAT: the undivided sweep's summaries and tables, byte for byte
  cmp "$tmp/whole/summary.csv" "$1/summary.csv" >&2 || fail "$2: summary.csv differs"
  cmp "$tmp/whole/summary.json" "$1/summary.json" >&2 || fail "$2: summary.json differs"
  diff -r "$tmp/whole/tables" "$1/tables" >&2 || fail "$2: the tables differ"
}
wait "$reference" || fail "the undivided sweep failed"
reference=""

# the array and its merge
one=$(workdir one)
submit "$one" "$tmp/block2"
completed "the array" 0
[[ $(states 0) == $'mmbench-sweep COMPLETED\nmmbench-sweep COMPLETED\nwrap COMPLETED' ]] ||
  fail "the array: not two shards and a merge: $(states 0)"
same "$one/results/sweeps/slurm_test" "the merged array"

# shard 2 cancelled once a run of it has ended: the merge can no longer start. As the doc says,
# the merge cancelled, then task 2 and the merge submitted again
two=$(workdir two)
first=$(($(last_job) + 1))
submit "$two" "$tmp/block2"
staging=$two/out/slurm_test/.shard2.mmbench-partial
finished() { ls "$staging"/runs/*/metrics.json 2>/dev/null | wc -l; }
begun() { (($(finished) >= 1)); }
wait_until 60 "a run of shard 2 ended" begun
scancel "$(squeue -h -n mmbench-sweep -o %F | head -n 1)_2"
wait_until 60 "shard 2 cancelled, shard 1 done" settled
kept=$(finished)
[[ $(states "$first") == $'mmbench-sweep CANCELLED\nmmbench-sweep COMPLETED\nwrap PENDING' &&
  ! -e $two/out/slurm_test/shard2 ]] || fail "shard 2 not cancelled mid-run: $(states "$first")"
scancel "$(squeue -h -n wrap -o %A)"
cp "$tmp/block2" "$tmp/resubmit"
edit "$tmp/resubmit" "sbatch --parsable sweep.sbatch" "sbatch --parsable --array=2 sweep.sbatch"
first=$(($(last_job) + 1))
submit "$two" "$tmp/resubmit"
completed "shard 2 resubmitted" "$first"
log=$two/logs/mmbench-sweep_$(squeue -h -t all -n mmbench-sweep -o %F | sort -n | tail -n 1)_2.log
grep -q "12 runs in this shard, $kept already done" "$log" ||
  fail "the resubmitted shard 2 did not resume its $kept runs: $(tail -n 1 "$log")"
same "$two/results/sweeps/slurm_test" "shard 2 cancelled and resubmitted"

echo "slurm_test: ok: the doc's job array and merge equal one process, also with shard 2" \
  "cancelled after $kept of its 12 runs and resubmitted ($((SECONDS - start)) s)"
