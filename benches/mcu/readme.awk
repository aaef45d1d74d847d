# Writes benches/mcu/README.md: the template (readme.md.in) with its `@MCU_TABLE@` line replaced
# by the MCU table built from results.csv and its `@KIND_TABLE@` line by the `fast` .text per
# light kind from kinds.csv. Arguments, in order: results.csv, kinds.csv, readme.md.in.
#
#   awk -f number.awk -f readme.awk results.csv kinds.csv readme.md.in > README.md
#
# run.sh does this after every full run, and alone with `bash benches/mcu/run.sh --report-only`.
BEGIN { FS = "," }
FNR == 1 { file++ }
# Fails unless the current line is the CSV header `expected`.
function header(expected) {
    if ($0 != expected) {
        print "readme.awk: unexpected header in " FILENAME ": " $0 > "/dev/stderr"
        failed = 1
        exit 1
    }
}
file == 1 && FNR == 1 {
    header("tier,scene,m0_instructions,m0_cycles,m4f_instructions,text_m0,text_m4f,rv32imc_instructions,text_rv32imc")
    next
}
file == 1 {
    name = $1
    sub(/ lines$/, ", by rows", name)
    sub(/ color$/, ", in colour", name)
    scene = "(" $2 ")"
    if ($2 == "d" || $2 == "e") scene = scene ", per light-point"
    text = ($6 == "" && $7 == "" && $9 == "") ? "(as above)" : n($6) " / " n($7) " / " n($9)
    table = table sprintf("| %s | %s | %s | %s | %s | %s | %s |\n", name, scene, n($3), n($4), n($5), n($8), text)
    rows++
    next
}
file == 2 && FNR == 1 {
    header("kind,text_m0,text_m4f,text_rv32imc")
    next
}
file == 2 {
    kinds = kinds sprintf("| %s | %s | %s | %s |\n", $1, n($2), n($3), n($4))
    next
}
$0 == "@KIND_TABLE@" {
    if (kinds == "") {
        print "readme.awk: no rows in kinds.csv" > "/dev/stderr"
        failed = 1
        exit 1
    }
    print "| `fast` light kind | .text added, M0 | M4F | RV32IMC |"
    print "|---|---|---|---|"
    printf "%s", kinds
    next
}
$0 == "@MCU_TABLE@" {
    if (!rows) {
        print "readme.awk: no rows in results.csv" > "/dev/stderr"
        failed = 1
        exit 1
    }
    print "| tier or backend | scene | M0 instructions/eval | M0 cycles/eval (est.) | M4F instructions/eval | RV32IMC instructions/eval | .text added, M0 / M4F / RV32IMC |"
    print "|---|---|---|---|---|---|---|"
    printf "%s", table
    placed = 1
    next
}
{ print }
END {
    if (failed) exit 1
    if (!placed) {
        print "readme.awk: the template has no @MCU_TABLE@ line" > "/dev/stderr"
        exit 1
    }
}
