"""Regenerate src/model/wind/tables.rs from docs/models.md §3."""
md = open('docs/models.md').read()


def table_after(title):
    lines = md[md.index(title):].split('\n')
    rows, started = [], False
    for line in lines[1:]:
        if line.startswith('|'):
            started = True
            rows.append([c.strip() for c in line.strip().strip('|').split('|')])
        elif started:
            break
    return rows[2:]


def num(c):
    c = c.replace('−', '-')
    return 0.0 if c in ('—', '-', '') else float(c)


out = ["//! Wind-force coefficient tables (`docs/models.md` §3), generated from the\n//! Markdown tables of `docs/models.md` by a script and checked by hand in\n//! `model::wind` tests. A dash in the paper is 0.\n//!\n//! Do not edit by hand: the tables are the paper's, digit for digit.\n\n// 3.14 is Isherwood's A1 at 150°, not π.\n#![allow(clippy::approx_constant)]\n"]
for name, title, n in [("ISHERWOOD_CX", "Table 3: A_n for C_X.", 7), ("ISHERWOOD_CY", "Table 4: B_n for C_Y.", 7), ("ISHERWOOD_CN", "Table 5: C_n for C_N.", 6)]:
    rows = table_after(title)
    out.append(f"/// {title} Rows: angle (deg), then the {n} coefficients, then SE.")
    out.append(f"pub const {name}: [[f64; {n + 2}]; {len(rows)}] = [")
    for r in rows:
        vals = [num(c) for c in r]
        assert len(vals) == n + 2, (name, r)
        out.append("    [" + ", ".join(repr(v) for v in vals) + "],")
    out.append("];\n")
rows = [r for r in table_after("Table 6: Isherwood's mean ship parameters by type.") if r[0] != '–']
out.append("/// Table 6: Isherwood's mean parameters by type (rows 1–11, loading\n/// conditions in the reconstructed physical order of `docs/models.md` §3.2):\n/// `2A_L/LOA², 2A_T/B², LOA/B, S/LOA, C/LOA, A_SS/A_L, M`.")
out.append(f"pub const TABLE_6: [[f64; 7]; {len(rows)}] = [")
for r in rows:
    out.append("    [" + ", ".join(repr(num(c)) for c in r[2:]) + f"], // {r[0]} {r[1]}")
out.append("];\n")
for name, title, pad in [("UEDA_ABSMAX_CX", "Absolute-max, C_X (Table 11):", 0), ("UEDA_ABSMAX_CY", "Absolute-max, C_Y (Table 12):", 1), ("UEDA_ABSMAX_CN", "Absolute-max, C_N (Table 13):", 1), ("UEDA_SE0_CX", "SE = 0, C_X (Table 14):", 0), ("UEDA_SE0_CY", "SE = 0, C_Y (Table 15):", 1), ("UEDA_SE0_CN", "SE = 0, C_N (Table 16):", 1)]:
    rows = table_after(title)
    out.append(f"/// {title} one row per Table 6 type (1–11), coefficients β0..β6 (β0 = 0 for C_Y and C_N).")
    out.append(f"pub const {name}: [[f64; 7]; {len(rows)}] = [")
    for r in rows:
        vals = [0.0] * pad + [num(c) for c in r[1:]]
        assert len(vals) == 7, (name, r)
        out.append("    [" + ", ".join(repr(v) for v in vals) + f"], // {r[0]}")
    out.append("];\n")
open('src/model/wind/tables.rs', 'w').write("\n".join(out))
