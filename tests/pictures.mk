# tests/pictures.mk: the pictures of README and the notes, made by the commands a user runs (included by
# the top Makefile).
#
#   make pictures    runs the default dam break (cases/dam_break.case: make run's case and frames) into
#                    PICTURES_DIR/dam_break and plots its series (isph plot: the front against Martin &
#                    Moyce 1952, the energy ledger), runs the Buchner (2002) impact
#                    (cases/dam_break_buchner.case) into PICTURES_DIR/dam_break_buchner and plots its probe
#                    P1 against the experiment and the delta-SPH of Marrone et al. (2011), then copies into
#                    PICTURES_IMG:
#                      dam_break_t0.26.png ... the labelled frames of PICTURES_FRAMES (frame N is at t = 0.02 N s:
#                                           the impact, the run-up, the jet falling back, the re-entry)
#                      dam_break_animation.png  the run's animation (APNG of every frame, as make run leaves it)
#                      dam_break_ledger.svg     the energy ledger (each sub-step's work summed, and KE + PE)
#                      dam_break_front.svg      the front against Martin & Moyce (1952)
#                      dam_break_buchner_P1.svg P1 / (rho g H) against t sqrt(g/H), with the references
#                    About 2.5 minutes of CPU (user time 138 s).
PICTURES_DIR ?= out/pictures
PICTURES_IMG = tests/measured/img
# frame number:time of the frames copied (output_every = 0.02 s in cases/dam_break.case)
PICTURES_FRAMES = 000013:0.26 000020:0.40 000035:0.70 000045:0.90
# Martin & Moyce's T = t sqrt(2 g / a), Z = x / a for the case's a = 0.146 m: t = 0.08626 T, x = 0.146 Z
PICTURES_FRONT_REF = cases/ref/dambreak_MartinMoyce1952.csv:Z:0.08626:0.146:Martin & Moyce (1952), a = 2.25 in
# Buchner's tank, H = 0.6 m: t sqrt(g/H) = 4.04351 t, P / (rho g H) = P / 5886 Pa (rho = 1000, g = 9.81)
PICTURES_P1_SCALES = --xscale '4.04351:t sqrt(g/H)' --yscale '1.698947e-4:P1 / (rho g H)'
PICTURES_P1_REFS = --ref 'cases/ref/dambreak_Buchner2002_pressure_P1.csv:P_star:1:1:Buchner (2002), experiment' \
  --ref 'cases/ref/dambreak_Marrone2011_deltaSPH_P1.csv:P_star_H40:1:1:Marrone et al. (2011), delta-SPH, H/40' \
  --ref 'cases/ref/dambreak_Marrone2011_deltaSPH_P1.csv:P_star_H80:1:1:Marrone et al. (2011), delta-SPH, H/80'

.PHONY: pictures
pictures: $(BIN)
	@rm -rf $(PICTURES_DIR)/dam_break $(PICTURES_DIR)/dam_break_buchner
	@mkdir -p $(PICTURES_DIR)/dam_break $(PICTURES_DIR)/dam_break_buchner $(PICTURES_IMG)
	$(BIN) run $(DEFAULT_CASE) -o $(PICTURES_DIR)/dam_break --quiet --format png
	$(BIN) plot $(PICTURES_DIR)/dam_break --quiet --format svg --ref "$(PICTURES_FRONT_REF)"
	$(BIN) run cases/dam_break_buchner.case -o $(PICTURES_DIR)/dam_break_buchner --quiet --format png
	$(BIN) plot $(PICTURES_DIR)/dam_break_buchner --quiet --format svg --y p_probe1 $(PICTURES_P1_SCALES) \
	  --title 'far-wall pressure P1, H/40' $(PICTURES_P1_REFS)
	@for f in $(PICTURES_FRAMES); do \
	  echo "cp $(PICTURES_DIR)/dam_break/frame_$${f%%:*}.png $(PICTURES_IMG)/dam_break_t$${f#*:}.png"; \
	  cp $(PICTURES_DIR)/dam_break/frame_$${f%%:*}.png $(PICTURES_IMG)/dam_break_t$${f#*:}.png || exit 1; \
	done
	cp $(PICTURES_DIR)/dam_break/animation.png $(PICTURES_IMG)/dam_break_animation.png
	cp $(PICTURES_DIR)/dam_break/plot_ledger.svg $(PICTURES_IMG)/dam_break_ledger.svg
	cp $(PICTURES_DIR)/dam_break/plot_front.svg $(PICTURES_IMG)/dam_break_front.svg
	cp $(PICTURES_DIR)/dam_break_buchner/plot_p_probe1.svg $(PICTURES_IMG)/dam_break_buchner_P1.svg
	@ls -l $(PICTURES_IMG)
