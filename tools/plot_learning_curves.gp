# Learning curves (steps per episode, moving average over 10 episodes) from `game agent train
# --curve` CSV files. Usage:
#   gnuplot -e "out='curves.png'; files='a.csv b.csv'; titles='mc2d mc3d'" tools/plot_learning_curves.gp
set terminal pngcairo size 900,500 font ",10"
set output out
set datafile separator ","
set key autotitle columnhead
set xlabel "episode"
set ylabel "steps per episode (moving average of 10)"
set logscale y
set grid
# Moving average of the last 10 values of column 2, restarted for each file.
samples(x) = $0 > 9 ? 10 : ($0 + 1)
avg10(x) = (shift10(x), (b0 + b1 + b2 + b3 + b4 + b5 + b6 + b7 + b8 + b9) / samples($0))
shift10(x) = (b9 = b8, b8 = b7, b7 = b6, b6 = b5, b5 = b4, b4 = b3, b3 = b2, b2 = b1, b1 = b0, b0 = x)
init(x) = (b0 = b1 = b2 = b3 = b4 = b5 = b6 = b7 = b8 = b9 = 0)
plot for [i=1:words(files)] word(files, i) using 1:(($0 == 0 ? init(0) : 0), avg10($2)) with lines lw 2 title word(titles, i)
