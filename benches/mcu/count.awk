# Counts the executed instructions of QEMU's single-step exec trace per region and address.
# Input: the trace (a line per executed instruction, "... [cs_base/pc/flags/cflags] symbol").
# Variables: begin, end (the markers' addresses, 8 hex digits), branches (file: "pc<TAB>fall-through pc"
# for every conditional branch).
# Output: "N<TAB>region<TAB>pc<TAB>count<TAB>taken" for every region and address executed in it.
BEGIN {
    while ((getline line < branches) > 0) {
        split(line, f, "\t")
        fall[f[1]] = f[2]
    }
    region = 0
    inside = 0
    cb = ""
}
{
    # The pc is the field after the first "/": 8 hex digits (QEMU 7) or 16 (QEMU 8 and later).
    pc = substr($0, index($0, "/") + 1)
    pc = substr(pc, 1, index(pc, "/") - 1)
    pc = substr(pc, length(pc) - 7)
    if (cb != "") {
        if (pc != cb) taken[key]++
        cb = ""
    }
    if (pc == begin) { region++; inside = 1 }
    else if (pc == end) inside = 0
    if (inside) {
        key = region SUBSEP pc
        n[key]++
        if (pc in fall) cb = fall[pc]
    }
}
END {
    for (k in n) {
        split(k, f, SUBSEP)
        printf "N\t%d\t%s\t%d\t%d\n", f[1] - 1, f[2], n[k], taken[k]
    }
}
