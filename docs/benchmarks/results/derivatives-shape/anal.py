# anal.py F.casadi...: n_nodes, n_instructions, work size, live values and the operation mix.
import sys, casadi as ca, collections
opnames = {getattr(ca, n): n for n in dir(ca) if n.startswith('OP_')}
for path in sys.argv[1:]:
    f = ca.Function.load(path)
    fs = [f] + [g for g in f.find_functions()] if not f.is_a('SXFunction') else [f]
    for g in fs:
        if not g.is_a('SXFunction'): print(path, g.name(), g.class_name(), 'n_instr', g.n_instructions()); continue
        n = g.n_instructions()
        cnt = collections.Counter()
        last_use = {}
        defs = {}
        outs_written = 0
        for k in range(n):
            op = g.instruction_id(k)
            cnt[opnames.get(op, op)] += 1
            ins = g.instruction_input(k); o = g.instruction_output(k)
            if op not in (ca.OP_OUTPUT,):
                for x in o: defs[(x,k)] = k
            for x in ins:
                pass
        # simulate liveness on SSA: instruction k defines value k (for non-output ops); uses refer by work index -> need mapping
        # use work-index based: track current definer of each work slot
        cur = {}
        use_last = {}
        for k in range(n):
            op = g.instruction_id(k)
            ins = g.instruction_input(k); o = g.instruction_output(k)
            if op == ca.OP_INPUT: ins = []
            if op == ca.OP_OUTPUT:
                uses = [ins[0]]
            elif op in (ca.OP_CONST, ca.OP_INPUT, ca.OP_PARAMETER):
                uses = []
            else:
                uses = [x for x in ins if x >= 0][:2 if op not in (ca.OP_NEG, ca.OP_SQ, ca.OP_SQRT, ca.OP_SIN, ca.OP_COS, ca.OP_ASSIGN, ca.OP_INV, ca.OP_EXP, ca.OP_LOG, ca.OP_TWICE, ca.OP_FABS) else 1]
            for x in uses:
                if x in cur: use_last[cur[x]] = k
            if op != ca.OP_OUTPUT:
                cur[o[0]] = k
        # live count over time
        events = collections.Counter()
        for d, u in use_last.items():
            events[d] += 1; events[u] -= 1
        live = 0; mx = 0; tot = 0
        for k in range(n):
            live += events[k]; mx = max(mx, live); tot += live
        print(path.split('/')[-1], g.name(), 'n_nodes', g.n_nodes(), 'n_instr', n, 'sz_w', g.sz_w(), 'maxlive', mx, 'meanlive %.0f' % (tot / n),
              'nnz_out', sum(g.nnz_out(i) for i in range(g.n_out())))
        print('   ', ', '.join('%s %d' % kv for kv in cnt.most_common()))
