# Parameters of map_saver (private namespace). Every value below is the default.
file: map.yaml          # output: .yaml (+ .pgm next to it) or .map; relative paths to the cwd
mode: trinary           # trinary | scale | raw (map_server files)
occupied_thresh: 0.65   # values >= 100 * this are written occupied (trinary) (0, 1]
free_thresh: 0.196      # values <= 100 * this are written free (trinary) [0, occupied_thresh)
timeout: 0.0            # give up after this long without a map [s]; 0 = wait forever
