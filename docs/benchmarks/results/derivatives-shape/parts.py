# parts.py F.casadi: n_nodes of F and of each output (and pair of outputs) alone, CSE on.
import sys, casadi as ca
f = ca.Function.load(sys.argv[1])
x = f.sx_in(); y = f.call(x)
print(f.name(), 'n_nodes', f.n_nodes())
for k in range(f.n_out()):
    print('  ', f.name_out(k), 'nnz', y[k].nnz(), 'alone', ca.Function('g', x, [y[k]], {'cse': True}).n_nodes())
for a, b in [(0, 1), (0, 2), (1, 2)]:
    print('  ', f.name_out(a), '+', f.name_out(b), ca.Function('g', x, [y[a], y[b]], {'cse': True}).n_nodes())
