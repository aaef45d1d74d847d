# Rewrites the cost and flash columns of the crate README's tier table ("Which tier do I pick")
# from results.csv, scene (b): M0 cycles, M4F instructions, .text M0 / M4F. Arguments, in
# order: results.csv, the crate's README.md.
#
#   awk -f number.awk -f tiers.awk results.csv ../../README.md > README.md.new
BEGIN {
    FS = ","
    # The README's row names and the CSV's.
    tier["`fast`"] = "fast"
    tier["`precise`"] = "precise"
    tier["`float::LibmLight`"] = "libm"
    tier["`float::MicromathLight`"] = "micromath"
    tier["naive f32 + libm (for comparison)"] = "naive f32 + libm"
}
FNR == 1 { file++ }
file == 1 && FNR > 1 && $2 == "b" && $6 != "" {
    cycles[$1] = n($4); m4f[$1] = n($5); text[$1] = n($6) " / " n($7)
    next
}
file == 1 { next }
{
    line = $0
    if (substr(line, 1, 2) == "| ") {
        nf = split(line, cell, " \\| ")
        name = substr(cell[1], 3)
        if (name in tier) {
            t = tier[name]
            if (!(t in cycles)) {
                print "tiers.awk: results.csv has no row " t ",b" > "/dev/stderr"
                exit 1
            }
            cell[5] = cycles[t]; cell[6] = m4f[t]
            # The last cell keeps its closing " |".
            cell[7] = text[t] " |"
            line = "| " name
            for (i = 2; i <= nf; i++) line = line " | " cell[i]
            done[name] = 1
        }
    }
    print line
}
END {
    for (name in tier) if (!(name in done)) {
        print "tiers.awk: the README has no row " name > "/dev/stderr"
        exit 1
    }
}
