# Sourced by the scripts' tests (NAME_test.sh BUILD_DIR SOURCE_DIR [PYTHON]): sets
# build_dir, source_dir, python (default python3) and tmp (removed at exit), defines fail, and
# exits 77 (ctest: skipped) when PYTHON cannot import matplotlib and numpy (unless the test set
# needs_matplotlib=0 before).
test_name=$(basename "$0" .sh)
build_dir=$1
source_dir=$2
python=${3:-python3}

fail() {
  echo "$test_name: FAIL: $*" >&2
  exit 1
}

if [[ ${needs_matplotlib:-1} == 1 ]] && ! "$python" -c "import matplotlib, numpy" 2>/dev/null; then
  echo "$test_name: SKIP: $python cannot import matplotlib and numpy" >&2
  exit 77
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
