#!/bin/sh
# make.sh - write the ISO-MME folder 10146/ from the EV5 curves of
# ../nhtsa-10146-full/ (run from this folder: sh make.sh). Every sample is the
# EV5 text copied unchanged, on the implicit time axis of its row (NFP * DELT,
# DELT); the test fields are the EV5 header's (VEHTWT, CLSSPD in km/h, the
# barrier in words), the channel codes ours (ISO/TS 13499 RED B locations).
set -e
src=../nhtsa-10146-full
out=10146
rm -rf "$out"
mkdir -p "$out/Channel"
key() { printf '%-28s:%s\n' "$1" "$2"; }
{
    key "Data format edition number" "1.6"
    key "Laboratory test ref. number" "10146"
    key "Title" "NCAP - 2018 TOYOTA CAMRY LE 4-DOOR SEDAN"
    key "Type of the test" "FULL FRONTAL RIGID LOAD CELL BARRIER"
    key "Number of test objects" "1"
    key "Name of test object 1" "2018 TOYOTA CAMRY LE 4-DOOR SEDAN"
    key "Mass test object 1" "1719"
    key "Velocity test object 1" "57.09 km/h"
} >"$out/10146.mme"
# number  curve  code              name                               status
chans='1 093 10SECMLE0000ACX0 LEFT_REAR_SEAT_CROSSMEMBER_X ok
2 094 10SECMRI0000ACX0 RIGHT_REAR_SEAT_CROSSMEMBER_X ok
3 095 10ENGNTP0000ACX0 TOP_OF_ENGINE_X ok
4 096 10ENGNBO0000ACX0 BOTTOM_OF_ENGINE_X channel_failed
5 097 10SECMLE0000ACZ0 LEFT_REAR_SEAT_CROSSMEMBER_Z ok
6 001 11HEAD0000H3ACX0 DRIVER_HEAD_X ok
7 013 11CHST0000H3ACX0 DRIVER_CHEST_X ok'
{
    key "Instrumentation standard" "SAE J211"
    key "Number of channels" "7"
    echo "$chans" | while read -r n c code name st; do
        key "Name of channel $(printf %03d "$n")" "$code / $(echo "$name" | tr _ ' ')"
    done
} >"$out/Channel/10146.chn"
echo "$chans" | while read -r n c code name st; do
    f="$src/v10146.$c"
    {
        key "Name of the channel" "$(echo "$name" | tr _ ' ')"
        key "Channel code" "$code"
        key "Laboratory channel code" "NHTSA 10146 curve $c"
        key "Unit" "g"
        key "Reference channel" "implicit"
        key "Time of first sample" "$(head -1 "$f" | cut -f1)"
        key "Sampling interval" "0.0001"
        key "Number of samples" "$(wc -l <"$f" | tr -d ' ')"
        key "Data status" "$(echo "$st" | tr _ ' ')"
        [ "$st" = ok ] || key "Comments" "No valid data after 67ms"
        cut -f2 "$f"
    } >"$out/Channel/10146.$(printf %03d "$n")"
done
