# Prints run.sh's table from its measurements. Arguments, in order: sizes (core, backend, .text,
# .rodata), then per core (m0, m4f, rv) its instruction map (map.awk), its counts (count.awk) and
# its region announcements (the firmware's REGION lines). Variables: profile ("true" or "false"),
# cores (the cores measured, e.g. "m0 rv"; all three if empty), csv (a file to write
# the table to as CSV as well, or empty).
#
# Per region: instructions = the executions counted in it; M0 cycles = Σ executions × the
# instruction's cycles + 2 per taken conditional branch. Scenes (a)–(c) are per evaluation, net
# of the loop region (the same loop without the evaluation); the rig (d) is per light-point, the
# whole frame (render call, loop and output) less the empty region (the harness alone); so are
# regions of kind `lines` (the grid lit a row at a time: the calls, their loops and output), and
# per call those of kind `reaim` (a light re-aimed or moved in fixed point, the loop included).
# The M0 is the reference: its run gives the rows; the other cores' cells are looked up by
# backend and scene. Only the M0 has cycles (RV32IMC: instructions, as the M4F).
BEGIN {
    FS = "\t"
    core_of[2] = core_of[3] = core_of[4] = "m0"
    core_of[5] = core_of[6] = core_of[7] = "m4f"
    core_of[8] = core_of[9] = core_of[10] = "rv"
    label["m0"] = "M0"
    label["m4f"] = "M4F"
    label["rv"] = "RV32IMC"
    if (cores == "") cores = "m0 m4f rv"
    ncores = split(cores, core_list, " ")
    for (i = 1; i <= ncores; i++) measured[core_list[i]] = 1
}
FNR == 1 {
    for (i = 1; i < ARGC; i++) if (ARGV[i] == FILENAME) file = i
    c = core_of[file]
}
file == 1 { size[$1, $2] = $3; rodata[$1, $2] = $4; next }
file % 3 == 2 { cost[c, $1] = $2; fn[c, $1] = $5; entry[c, $1] = $6; next }
file % 3 == 0 {
    r = $2
    if (!((c, $3) in cost)) unknown[c]++
    ins[c, r] += $4
    cyc[c, r] += $4 * cost[c, $3] + 2 * $5
    f = fn[c, $3]
    if (!((c, r, f) in fins)) { nf[c, r]++; fname[c, r, nf[c, r]] = f }
    fins[c, r, f] += $4
    fcyc[c, r, f] += $4 * cost[c, $3] + 2 * $5
    if (entry[c, $3]) fcalls[c, r, f] += $4
    next
}
file % 3 == 1 {
    split($0, g, "|")
    r = g[2]
    kind[c, r] = g[3]; backend[c, r] = g[4]; scene[c, r] = g[5]; evals[c, r] = g[6]
    if (r + 1 > nr[c]) nr[c] = r + 1
    if (g[3] == "calibrate" || g[3] == "empty" || g[3] == "loop") special[c, g[3]] = r
    else region[c, g[4], g[5]] = r
    next
}
function fail(message) {
    print "run.sh: " message > "/dev/stderr"
    failed = 1
    exit 1
}
# Per evaluation, net of the loop (scenes) or of the harness (rig frames).
function net(what, c, r) {
    if (kind[c, r] == "frame" || kind[c, r] == "lines" || kind[c, r] == "reaim")
        return (what[c, r] - what[c, special[c, "empty"]]) / evals[c, r]
    return what[c, r] / evals[c, r] - what[c, special[c, "loop"]] / evals[c, special[c, "loop"]]
}
function cell(c, b, s, what,    r) {
    if (!((c, b, s) in region)) return "—"
    r = region[c, b, s]
    return sprintf("%.1f", net(what, c, r))
}
function added(c, b) {
    return ((c, b) in size) ? size[c, b] - size[c, "-"] : ""
}
function bytes(b) {
    if (!(("m0", b) in size)) return "—"
    return sprintf("+%d M0, +%d M4F, +%d RV32IMC", added("m0", b), added("m4f", b), added("rv", b))
}
END {
    if (failed) exit 1
    for (ci = 1; ci <= ncores; ci++) {
        c = core_list[ci]
        if (!((c, "calibrate") in special) || !((c, "empty") in special) || !((c, "loop") in special))
            fail(label[c] " run: the firmware announced no calibrate, empty or loop region")
        if (unknown[c]) fail(label[c] " run: " unknown[c] " executed addresses are not in the disassembly")
        r = special[c, "calibrate"]
        ci_ins = fins[c, r, "bench_calibrate"] + fins[c, r, "bench_calibrate_leaf"]
        ci_cyc = fcyc[c, r, "bench_calibrate"] + fcyc[c, r, "bench_calibrate_leaf"]
        if (ci_ins != 22) fail(label[c] " calibration: " ci_ins " instructions traced, 22 expected")
        if (c == "m0" && ci_cyc != 48) fail("M0 calibration: " ci_cyc " cycles estimated, 48 expected")
        if (c == "m0") calibration = ci_cyc
    }
    print "| tier or backend | scene | M0 instructions/eval | M0 cycles/eval (est.) | M4F instructions/eval | RV32IMC instructions/eval | .text bytes |"
    print "|---|---|---|---|---|---|---|"
    nb = 0
    for (r = 0; r < nr["m0"]; r++) {
        if (kind["m0", r] != "scene" && kind["m0", r] != "frame" && kind["m0", r] != "lines" && kind["m0", r] != "reaim") continue
        b = backend["m0", r]; s = scene["m0", r]
        if (!(b in seen)) { seen[b] = 1; order[++nb] = b }
        name = s
        if (kind["m0", r] == "frame" || s == "(d)" || s == "(e)") name = s " rig, per light-point"
        if (kind["m0", r] == "lines") name = name ", by rows"
        if (kind["m0", r] == "reaim") name = name " light, per call"
        printf "| %s | %s | %s | %s | %s | %s | %s |\n", b, name, cell("m0", b, s, ins), cell("m0", b, s, cyc), \
            cell("m4f", b, s, ins), cell("rv", b, s, ins), bytes(b)
        if (csv != "") {
            # New columns go last: tests/readme.rs and tiers.awk read the first seven by position.
            if (!csv_header++)
                print "tier,scene,m0_instructions,m0_cycles,m4f_instructions,text_m0,text_m4f,rv32imc_instructions,text_rv32imc" > csv
            letter = substr(s, 2, 1)
            printf "%s,%s,%s,%s,%s,%s,%s,%s,%s\n", b, letter, cell("m0", b, s, ins), cell("m0", b, s, cyc), \
                cell("m4f", b, s, ins), added("m0", b), added("m4f", b), cell("rv", b, s, ins), added("rv", b) > csv
        }
    }
    print ""
    line = ""
    for (i = 1; i <= nb; i++) {
        b = order[i]
        if (!(("m0", b, "(d)") in region)) continue
        r = region["m0", b, "(d)"]
        part = sprintf("%s %.0f instructions, %.0f cycles on the M0", b, \
            ins["m0", r] - ins["m0", special["m0", "empty"]], cyc["m0", r] - cyc["m0", special["m0", "empty"]])
        if (("m4f", b, "(d)") in region) {
            r = region["m4f", b, "(d)"]
            part = part sprintf(", %.0f instructions on the M4F", ins["m4f", r] - ins["m4f", special["m4f", "empty"]])
        }
        if (("rv", b, "(d)") in region) {
            r = region["rv", b, "(d)"]
            part = part sprintf(", %.0f on RV32IMC", ins["rv", r] - ins["rv", special["rv", "empty"]])
        }
        line = line (line == "" ? "" : "; ") part
    }
    if (line != "")
        print "Rig (d) per frame (8 lights × 256 points; the render call with its loop and output): " line "."
    lr = special["m0", "loop"]
    printf "Scenes (a)–(c) are net of the loop alone (%.1f instructions, %.1f cycles per point on the M0", \
        ins["m0", lr] / evals["m0", lr], cyc["m0", lr] / evals["m0", lr]
    if ("m4f" in measured) {
        lr = special["m4f", "loop"]
        printf "; %.1f instructions on the M4F", ins["m4f", lr] / evals["m4f", lr]
    }
    if ("rv" in measured) {
        lr = special["rv", "loop"]
        printf "; %.1f on RV32IMC", ins["rv", lr] / evals["rv", lr]
    }
    print "); the rig is net of the empty harness only."
    if (("m0", "-") in size) {
        printf ".text: an empty firmware (the same points, no evaluation) has %d bytes on the M0, %d on the M4F and %d on RV32IMC; the column is what a firmware evaluating only that backend over scene (b) adds to it", \
            size["m0", "-"], size["m4f", "-"], size["rv", "-"]
        sep = ". It adds .rodata (constants and the light): "
        for (i = 1; i <= nb; i++) {
            b = order[i]
            if (!(("m0", b) in rodata)) continue
            printf "%s%s +%d M0, +%d M4F, +%d RV32IMC", sep, b, rodata["m0", b] - rodata["m0", "-"], \
                rodata["m4f", b] - rodata["m4f", "-"], rodata["rv", b] - rodata["rv", "-"]
            sep = "; "
        }
        print "."
    }
    printf "M0 cycles: ARMv6-M timing table, zero wait states; the calibration sequence gave %d cycles, as expected.\n", calibration
    if (profile != "true") exit 0
    for (ci = 1; ci <= ncores; ci++) {
        c = core_list[ci]
        for (r = 0; r < nr[c]; r++) {
            if (kind[c, r] != "scene" && kind[c, r] != "frame" && kind[c, r] != "lines" && kind[c, r] != "reaim") continue
            unit = (scene[c, r] == "(d)" || scene[c, r] == "(e)") ? "light-point" : kind[c, r] == "reaim" ? "call" : "eval"
            printf "\n%s %s %s — per %s, loop included (instructions%s, calls, function):\n", label[c], \
                backend[c, r], scene[c, r], unit, c == "m0" ? ", est. cycles" : ""
            # By instructions, most first (insertion sort: a few dozen functions).
            n = nf[c, r]
            for (i = 1; i <= n; i++) idx[i] = fname[c, r, i]
            for (i = 2; i <= n; i++) {
                v = idx[i]
                for (j = i - 1; j >= 1 && fins[c, r, idx[j]] < fins[c, r, v]; j--) idx[j + 1] = idx[j]
                idx[j + 1] = v
            }
            for (i = 1; i <= n; i++) {
                f = idx[i]
                if (fins[c, r, f] / evals[c, r] < 0.05) continue
                if (c == "m0")
                    printf "  %9.1f %9.1f %6.2f  %s\n", fins[c, r, f] / evals[c, r], fcyc[c, r, f] / evals[c, r], \
                        fcalls[c, r, f] / evals[c, r], f
                else
                    printf "  %9.1f %6.2f  %s\n", fins[c, r, f] / evals[c, r], fcalls[c, r, f] / evals[c, r], f
            }
        }
    }
}
