cd /work/main
echo "loadavg_before: $(cat /proc/loadavg)"; S=$(date +%s)
build/casadyn-bench /work/main/.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots/talos_data/robots/talos_reduced.urdf --time-casadi /tmp/dv/ad/casadi --library casadyn-compiled-ad > /tmp/dv/ad/ad.json; echo "ad rc $? $(( $(date +%s)-S )) s"
echo "loadavg_mid1: $(cat /proc/loadavg)"
build/casadyn-bench /work/main/.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots/talos_data/robots/talos_reduced.urdf --time-casadi /tmp/dv/an/casadi --library casadyn-compiled-analytical > /tmp/dv/ad/an.json; echo "an rc $? $(( $(date +%s)-S )) s"
echo "loadavg_mid2: $(cat /proc/loadavg)"
build/casadyn-bench-pinocchio /work/main/.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots/talos_data/robots/talos_reduced.urdf --floating --functions inverse_dynamics_derivatives,forward_dynamics_derivatives > /tmp/dv/ad/pin.json; echo "pin rc $? $(( $(date +%s)-S )) s"
echo "loadavg_after: $(cat /proc/loadavg)"
