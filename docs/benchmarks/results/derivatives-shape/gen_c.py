# gen_c.py F.casadi DIR: the C file CasADi generates for F (as casadyn-bench --time-casadi does).
import sys, casadi as ca, os
src, outdir = sys.argv[1], sys.argv[2]
f = ca.Function.load(src)
os.makedirs(outdir, exist_ok=True)
cg = ca.CodeGenerator(f.name() + '.c', {'with_header': False})
cg.add(f)
cg.generate(outdir + '/')
