#!/bin/sh
# port/bare/size.sh FLOAT_ELF DOUBLE_ELF: the body of make size (port/bare/bare.mk
# sets QEMU MACHINE SIZE NM CASE).
#
# Prints, for the float and the double image: text, data and bss (the bss
# split into the solver's arena, the RAM files and the rest), the arena the
# built-in case needs on the target (asked of the image itself: `--info` under
# qemu, since the target's long and size_t are 4 bytes, not the host's 8),
# and the largest scene of the same mix that fits in 256 KiB and in 1 MiB of
# RAM, for capacity.neighbours (entries per fluid particle) = the case's value
# (0 when it has none: from the kernel) and = NEIGHBOURS_LOW.
#
# The RAM a scene needs: fixed + arena, fixed = .data + the .bss without the
# arena and the RAM files + STACK + HEAP (what the board must reserve: the
# full run measures 3.5 KiB of stack and 1.5 KiB of C-library heap).
set -eu
STACK=${STACK:-4096}
HEAP=${HEAP:-4096}
NEIGHBOURS_LOW=${NEIGHBOURS_LOW:-24}

info() { # ELF [ARGS]: the image's "cortex-m arena" line, as "bytes per-particle"
  elf=$1
  shift
  args=isph,arg=--info
  for a in "$@"; do args="$args,arg=$(printf '%s' "$a" | sed 's/,/,,/g')"; done # qemu: ",," is a comma
  timeout 60 $QEMU -M "$MACHINE" -nographic -monitor none -serial none \
    -semihosting-config "enable=on,target=native,arg=$args" -kernel "$elf" 2>&1 |
    awk '$1 == "cortex-m" && $2 == "arena" { print $3, substr($5, 2) } $1 == "cortex-m" && $2 == "case" { n = $5 }
         END { if (n == "") exit 1 }'
}

sym() { # ELF NAME: bytes of the data symbol NAME, 0 when absent
  $NM -S -t d "$1" | awk -v s="$2" '$4 == s && $3 ~ /^[bBdD]$/ { print $2 + 0; f = 1 } END { if (!f) print 0 }'
}

sect() { # ELF SECTION: its bytes
  $SIZE -A -d "$1" | awk -v s="$2" '$1 == s { print $2; f = 1 } END { if (!f) print 0 }'
}

k_case=$(awk -F= '$1 ~ /^[ \t]*capacity.neighbours[ \t]*$/ { gsub(/[ \t]/, "", $2); print $2 }' "$CASE")
k_case=${k_case:-0} # 0: from the kernel (src/sim.c)
echo "make size: Cortex-M4 images (newlib), case $CASE"
printf '%-8s %9s %7s %9s %9s %9s %7s %7s %7s\n' image text data bss "(arena" "RAM files" "rest)" heap stack
rows=""
for elf in "$@"; do
  case $elf in *double*) prec=double ;; *) prec=float ;; esac
  text=$(sect "$elf" .text)
  exidx=$(sect "$elf" .ARM.exidx)
  data=$(sect "$elf" .data)
  bss=$(sect "$elf" .bss)
  arena=$(sym "$elf" arena)
  ramf=$(sym "$elf" ram)
  rest=$((bss - arena - ramf))
  printf '%-8s %9d %7d %9d %9d %9d %7d %7d %7d\n' "$prec" $((text + exidx)) "$data" "$bss" "$arena" "$ramf" "$rest" \
    "$(sect "$elf" .heap)" "$(sect "$elf" .stack)"
  fixed=$((data + rest + STACK + HEAP))
  for k in "$k_case" "$NEIGHBOURS_LOW"; do
    plan=$(info "$elf" --set "capacity.neighbours=$k")
    rows="$rows$prec $k $plan $fixed
"
  done
done
echo
echo "arena of the built-in case on the target, and the largest scene of its mix in RAM"
echo "(fixed = .data + rest of .bss + stack $STACK + heap $HEAP bytes; scene = fixed + particles x bytes per particle):"
printf '%-8s %11s %12s %14s %7s %14s %14s\n' image neighbours "arena bytes" "per particle" fixed "in 256 KiB" "in 1 MiB"
printf '%s' "$rows" | awk '{
  per = $4; fixed = $5
  n256 = int((262144 - fixed) / per); n1m = int((1048576 - fixed) / per)
  printf "%-8s %11s %12d %14.1f %7d %8d parts %8d parts\n", $1, $2, $3, per, fixed, n256, n1m
}'
