#!/usr/bin/env bash
# Writes the seed corpus (corpus/<target>/) from the bundled data. Run from anywhere; needs jq.
# The vehicle seeds are whole vehicle files with their subsystem files inlined and each mesh
# solid replaced by a box of the same mass (the fuzz target reads no file but its input).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
data="$here/../data"
corpus="$here/corpus"
rm -rf "$corpus"
mkdir -p "$corpus"/{vehicle_spec,calibration_spec,test_definition,time_history_csv,measured_csv,rpc3}

inline_vehicle='
def box: {shape: "box", mass_kg: .mass_kg, center_m: .mesh_position_m, size_m: [0.5, 0.5, 0.5]};
.bodies = $bodies[0]
| walk(if type == "object" and has("mesh")
       then (if has("shape") then ({name} + box) else {name, parts: [box]} end)
       else . end)'
for dir in "$data"/vehicles/*/; do
  truck=$(basename "$dir")
  jq -c --slurpfile bodies "$dir/bodies.json" "$inline_vehicle" "$dir/vehicle.json" \
    > "$corpus/vehicle_spec/$truck.json"
done

# One seed switches model extensions on (bench/extensions/), with a parameter set.
jq -c '.extensions = [{"id": "battery_rattle", "gap_m": 0.002}, {"id": "rear_backlash"}]' \
  "$corpus/vehicle_spec/traigo80.json" > "$corpus/vehicle_spec/traigo80_extensions.json"

jq -c . "$data/calibration/published.json" > "$corpus/calibration_spec/published.json"
for dir in "$data"/tests/*/; do
  jq -c . "$dir/test.json" > "$corpus/test_definition/$(basename "$dir").json"
done

head -n 6 "$data/tests/traigo80-bump-11kmh/average.csv" > "$corpus/time_history_csv/average_head.csv"
printf 'time_s,hub_FL_Fz [N],pitch [rad]\r\n0,1.5e4,0\r\n0.001,1.51e4,-2.5e-4\r\n0.002,1.49e4,1e-3\r\n' \
  > "$corpus/time_history_csv/units_crlf.csv"

# The measured_csv target checks against sensors FL and CH, 4 samples at 1 kHz.
printf 'time_s,FL_ax,FL_az,CH_ax,CH_ay,CH_az\n0,0.1,-0.2,0.01,0,0.3\n0.001,0.2,-0.1,0.02,0.001,0.25\n0.002,0.15,0.4,-0.01,0,0.2\n0.003,0.1,0.5,0,0.002,0.1\n' \
  > "$corpus/measured_csv/fl_ch.csv"
printf 'time_s,FL_ax [m/s^2],FL_az [m/s^2],CH_ax,CH_ay,CH_az\n0,0,0,0,0,0\n0.001,1,2,3,4,5\n0.002,1,2,3,4,5\n0.003,1,2,3,4,5\n' \
  > "$corpus/measured_csv/units.csv"

# RPC III seeds, built byte by byte (loads/rpc3_header.h): 128-byte header entries, a keyword
# in 32 bytes and its value in 96, NUL padded, four to a 512-byte block; then the data groups.
rpc3_entry() {
  printf '%s' "$1"; head -c $((32 - ${#1})) /dev/zero
  printf '%s' "$2"; head -c $((96 - ${#2})) /dev/zero
}
rpc3_header() {  # <format> <data type> <extra keyword value pairs...>: 12 entries, 3 blocks
  local format=$1 type=$2; shift 2
  rpc3_entry FORMAT "$format"; rpc3_entry NUM_HEADER_BLOCKS 3; rpc3_entry NUM_PARAMS 12
  rpc3_entry FILE_TYPE TIME_HISTORY; rpc3_entry DELTA_T 0.001; rpc3_entry CHANNELS 2
  rpc3_entry PTS_PER_FRAME 4; rpc3_entry PTS_PER_GROUP 4; rpc3_entry FRAMES 2
  rpc3_entry DATA_TYPE "$type"
  while [ $# -gt 0 ]; do rpc3_entry "$1" "$2"; shift 2; done
}
# Two frames of 4 points, channel 1 then channel 2 in each group: float32 little endian
# (1, 2, -1, 0.5 ...), and 16-bit integers big endian scaled by SCALE.CHAN_n.
one='\x00\x00\x80\x3f' two='\x00\x00\x00\x40' minus='\x00\x00\x80\xbf' half='\x00\x00\x00\x3f'
{
  rpc3_header BINARY_IEEE_LITTLE_END FLOATING_POINT DESC.CHAN_1 FL_az UNITS.CHAN_1 'm/s^2'
  for _ in 1 2; do printf "$one$two$minus$half$half$one$two$minus"; done
} > "$corpus/rpc3/float_le.rsp"
{
  rpc3_header BINARY_IEEE_BIG_END SHORT_INTEGER SCALE.CHAN_1 0.5 SCALE.CHAN_2 2
  for _ in 1 2; do printf '\x00\x01\x00\x02\xff\xff\x7f\xff\x80\x00\x00\x00\x00\x10\x01\x00'; done
} > "$corpus/rpc3/short_be.rsp"
