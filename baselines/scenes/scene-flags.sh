# Sourced by train-es.sh and train-ppo.sh: the env flags of one of the field's scenes, into the
# array `env` (exits 2 on an unknown scene).
case "$1" in
  roundabout) env=(--env udssc-roundabout) ;;
  merge) env=(--env merge) ;;
  figure-eight) env=(--env cross --n-humans 7 --n-agents 7 --reward flow) ;;
  bottleneck) env=(--env bottleneck) ;;
  *) echo "unknown scene $1: roundabout, merge, figure-eight or bottleneck" >&2; exit 2 ;;
esac
