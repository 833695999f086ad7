# measurement only: (a) inputs read through one pointer per input, checked once, with a zero
# block for a null input; (b) additionally the output guards dropped (NOT API-preserving)
import re, sys
src, mode, dst = sys.argv[1], sys.argv[2], sys.argv[3]
s = open(src).read()
ins = sorted(set(int(m) for m in re.findall(r"arg\[(\d+)\]\? arg\[\d+\]\[\d+\] : 0", s)))
maxk = max([int(k) for k in re.findall(r"arg\[\d+\]\? arg\[\d+\]\[(\d+)\] : 0", s)] + [0]) + 1
s = re.sub(r"arg\[(\d+)\]\? arg\[\d+\]\[(\d+)\] : 0", r"in\1[\2]", s)
decl = "static const casadi_real casadyn_zeros[%d];\n" % maxk
head = "".join("  const casadi_real* in%d = arg[%d] ? arg[%d] : casadyn_zeros;\n" % (i, i, i) for i in ins)
s = s.replace("static int casadi_f0(", decl + "static int casadi_f0(", 1)
i = s.index("static int casadi_f0(")
j = s.index("{", i) + 1
s = s[:j] + "\n" + head + s[j:]
if mode == "b":
    s = re.sub(r"if \(res\[(\d+)\]!=0\) ", "", s)
open(dst, "w").write(s)
