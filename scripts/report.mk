# The batch report: every figure, model, prediction and metric of erkit's
# sample data (data/) and, when present, of the measured MR records in
# ../shared/data, into report/.  Run from the top of the tree:
#
#     make report                       (the top-level Makefile calls this)
#     make -f scripts/report.mk [-j2] [BIN=obj/bin] [SHARED=../shared/data]
#
# The chain: records (data/, SHARED) -> models (erfit) -> tables (the
# scripts/fig-*.sh pipelines, report/data/*.csv) -> figures (gnuplot,
# scripts/fig-*.gp, report/*.png and *.svg) -> index (report/index.md and
# the self-contained report/index.html).  Each step is a file with its real
# prerequisites (the programs, the scripts, the records), so only what
# changed is redone, and parallel runs are safe (every recipe writes a
# temporary file and renames it).  Without gnuplot the tables and the index
# are still written, and that is said once.
#
# BIN is obj/bin by default rather than bin/: the top-level Makefile copies
# the programs into bin/ on every run, which would make everything look new.

BIN     = obj/bin
R       = report
DATA    = data
SHARED  = ../shared/data
GNUPLOT = gnuplot
S       = scripts

comma := ,
T = $(R)/data
M = $(R)/models

ENV = ERKIT_BIN=$(abspath $(BIN)) ERKIT_DATA=$(abspath $(DATA)) \
      ERKIT_SHARED=$(abspath $(SHARED)) GNUPLOT=$(GNUPLOT) LC_ALL=C

HAVE_GNUPLOT := $(shell command -v $(GNUPLOT) >/dev/null 2>&1 && echo yes)
QUAKE  := $(wildcard $(SHARED)/mr-quake/quake-*A.csv)
MRSINE := $(wildcard $(SHARED)/mr-sine/sine-*.csv)
MRRHEO := $(wildcard $(SHARED)/mr-rheometer/flowcurves.csv)
HAVE_SHARED := $(if $(and $(QUAKE),$(MRSINE)),yes)
GM01   := $(wildcard $(SHARED)/ground-motion/elcentro-1940-ns-0.01s.csv)
GM02   := $(wildcard $(SHARED)/ground-motion/elcentro-1940-ns-0.02s.csv)
HAVE_GM := $(if $(and $(GM01),$(GM02)),yes)

ERFLOW = $(BIN)/erflow
ERDAMP = $(BIN)/erdamp
ERTRANSIENT = $(BIN)/ertransient
ERFIT = $(BIN)/erfit
ERPREDICT = $(BIN)/erpredict
ERIDENT = $(BIN)/erident
ERCONTROL = $(BIN)/ercontrol

LIB = $(S)/figlib.sh
PLOT = $(S)/plot.sh $(S)/style.gp

LARGE_SINE = $(DATA)/large-E0-sine.csv $(DATA)/large-E0.6-sine.csv \
	$(DATA)/large-E1.3-sine.csv $(DATA)/large-E1.9-sine.csv \
	$(DATA)/large-E2.5-sine.csv $(DATA)/large-E3.2-sine.csv
NO13_SINE = $(filter-out $(DATA)/large-E1.3-sine.csv,$(LARGE_SINE))

# The figures: report/NAME.png and .svg, drawn by scripts/NAME.gp.
FIGS = fig-3.3 fig-3.4 fig-3.5 fig-3.7 fig-3.8 fig-6.1 fig-B.3 fig-B.4 \
	fig-6.2 fig-6.22 fig-6.25 fig-6.26 \
	fig-6.27 fig-6.28 fig-6.29 fig-6.30 fig-6.32 fig-6.33 fig-6.34 fig-6.35 \
	fig-B.9 fig-B.10 fig-annulus
ifeq ($(HAVE_SHARED),yes)
FIGS += fig-mr-quake fig-mr-quake-hys fig-mr-loops-hys
endif
ifeq ($(HAVE_GM),yes)
FIGS += fig-ctl-dyke fig-ctl-peaks fig-ctl-loops fig-ctl-er
endif

PNGS = $(FIGS:%=$(R)/%.png)
SVGS = $(FIGS:%=$(R)/%.svg)
METRICS = $(R)/metrics-models.csv $(R)/metrics-ident.csv

# The tables each figure draws (and what the index lists).
TABLES = $(T)/fig-3.3.csv $(T)/fig-3.5.csv $(T)/fig-3.7.csv $(T)/fig-3.8.csv \
	$(T)/fig-B.3.csv $(T)/fig-6.2.csv $(T)/fig-6.22.csv $(T)/fig-6.25.csv \
	$(T)/fig-6.27.csv $(T)/grid-E3.2.csv $(T)/fit-E3.2.csv $(T)/pred-E0.csv \
	$(T)/pred-E3.2.csv $(T)/pred-E1.3.csv $(T)/fig-B.9.csv \
	$(T)/fig-annulus.csv $(T)/fig-annulus-n.csv
ifeq ($(HAVE_SHARED),yes)
TABLES += $(T)/pred-quake-0.2A.csv $(T)/pred-quake-1.0A.csv
TABLES += $(T)/fig-mr-quake-hys.csv $(T)/fig-mr-quake-hys-e.csv $(T)/fig-mr-loops-hys.csv
endif
ifeq ($(HAVE_GM),yes)
TABLES += $(T)/ctl-dyke.csv $(T)/ctl-peaks.csv $(T)/ctl-er.csv
endif

ifeq ($(HAVE_GNUPLOT),yes)
report: $(R)/index.html $(R)/index.md
else
report: no-gnuplot $(R)/index.html $(R)/index.md
no-gnuplot:
	@echo "report: $(GNUPLOT) not found: writing the tables and the index without figures"
endif

report-tables: $(TABLES) $(METRICS)

# index.html and index.md are written together, by one run
$(R)/index.md: $(R)/index.html
	@:
$(R)/index.html: $(TABLES) $(METRICS) $(S)/report-index.sh \
		$(if $(HAVE_GNUPLOT),$(PNGS) $(SVGS)) $(FIGS:%=$(S)/%.gp)
	@mkdir -p $(R)
	sh $(S)/report-index.sh $(R) $(if $(HAVE_GNUPLOT),,--no-figures) $(FIGS)

# ---- figures ---------------------------------------------------------
$(R)/%.png: $(S)/%.gp $(PLOT)
	@mkdir -p $(R); echo "gnuplot $(S)/$*.gp > $@"
	@$(ENV) sh $(S)/plot.sh $(S)/$*.gp $(T) $@
$(R)/%.svg: $(S)/%.gp $(PLOT)
	@mkdir -p $(R); echo "gnuplot $(S)/$*.gp > $@"
	@$(ENV) sh $(S)/plot.sh $(S)/$*.gp $(T) $@

# which tables each figure reads
fig = $(R)/$(1).png $(R)/$(1).svg
$(call fig,fig-3.3) $(call fig,fig-3.4): $(T)/fig-3.3.csv
$(call fig,fig-3.5): $(T)/fig-3.5.csv
$(call fig,fig-3.7): $(T)/fig-3.7.csv
$(call fig,fig-3.8): $(T)/fig-3.8.csv
$(call fig,fig-B.3) $(call fig,fig-B.4) $(call fig,fig-6.1): $(T)/fig-B.3.csv
$(call fig,fig-6.2): $(T)/fig-6.2.csv
$(call fig,fig-6.22) $(call fig,fig-6.26): $(T)/fig-6.22.csv
$(call fig,fig-6.25): $(T)/fig-6.25.csv
$(call fig,fig-6.27): $(T)/fig-6.27.csv
$(call fig,fig-6.28): $(T)/grid-E3.2.csv
$(call fig,fig-6.29): $(T)/grid-E3.2.csv $(T)/fit-E3.2.csv
$(call fig,fig-6.30): $(T)/fit-E3.2.csv
$(call fig,fig-6.32): $(T)/pred-E0.csv
$(call fig,fig-6.33) $(call fig,fig-6.34): $(T)/pred-E3.2.csv
$(call fig,fig-6.35): $(T)/pred-E1.3.csv
$(call fig,fig-B.9) $(call fig,fig-B.10): $(T)/fig-B.9.csv
$(call fig,fig-mr-quake): $(T)/pred-quake-0.2A.csv $(T)/pred-quake-1.0A.csv
$(call fig,fig-ctl-dyke) $(call fig,fig-ctl-loops): $(T)/ctl-dyke.csv
$(call fig,fig-ctl-peaks): $(T)/ctl-peaks.csv
$(call fig,fig-ctl-er): $(T)/ctl-er.csv
$(call fig,fig-mr-quake-hys): $(T)/fig-mr-quake-hys.csv $(T)/fig-mr-quake-hys-e.csv
$(call fig,fig-mr-loops-hys): $(T)/fig-mr-loops-hys.csv
$(call fig,fig-annulus): $(T)/fig-annulus.csv $(T)/fig-annulus-n.csv

# ---- tables: one pipeline each (scripts/fig-*.sh) -------------------------
# run a table script: $(call table,SCRIPT,ARGS)
table = @mkdir -p $(T); echo "$(1) $(2) > $@"; \
	$(ENV) sh $(S)/$(1) $(2) >$@.tmp && mv $@.tmp $@

$(T)/fig-3.3.csv: $(S)/fig-3.3.sh $(ERFLOW)
	$(call table,fig-3.3.sh)
$(T)/fig-3.5.csv: $(S)/fig-3.5.sh $(DATA)/gap-sweep.csv $(ERFLOW)
	$(call table,fig-3.5.sh,$(DATA)/gap-sweep.csv)
$(T)/fig-3.7.csv: $(S)/fig-3.7.sh $(LIB) $(ERTRANSIENT)
	$(call table,fig-3.7.sh)
$(T)/fig-3.8.csv: $(S)/fig-3.8.sh $(ERTRANSIENT) $(ERFLOW)
	$(call table,fig-3.8.sh)
$(T)/fig-B.3.csv: $(S)/fig-B.3.sh $(ERFLOW)
	$(call table,fig-B.3.sh)
$(T)/fig-6.2.csv: $(S)/fig-6.2.sh $(LIB) $(DATA)/flowcurves.csv $(ERIDENT)
	$(call table,fig-6.2.sh,$(DATA)/flowcurves.csv)
$(T)/fig-6.22.csv: $(S)/fig-6.22.sh $(LIB) $(LARGE_SINE) $(ERDAMP)
	$(call table,fig-6.22.sh,$(LARGE_SINE))
$(T)/fig-6.25.csv: $(S)/fig-6.25.sh $(LIB) $(LARGE_SINE) $(ERDAMP)
	$(call table,fig-6.25.sh,$(LARGE_SINE))
$(T)/fig-6.27.csv: $(S)/fig-6.27.sh $(LIB) $(DATA)/large-E3.2-sine.csv $(ERFIT)
	$(call table,fig-6.27.sh,$(DATA)/large-E3.2-sine.csv)
$(T)/grid-E3.2.csv: $(S)/fig-6.28.sh $(LIB) $(M)/large-E3.2.model $(ERPREDICT)
	$(call table,fig-6.28.sh,$(M)/large-E3.2.model)
$(T)/fit-E3.2.csv: $(S)/fig-6.32.sh $(LIB) $(M)/large-E3.2.model $(DATA)/large-E3.2-sine.csv $(ERPREDICT)
	$(call table,fig-6.32.sh,$(M)/large-E3.2.model $(DATA)/large-E3.2-sine.csv)
$(T)/pred-E%.csv: $(S)/fig-6.32.sh $(LIB) $(M)/large-E%.model $(DATA)/large-E%-random.csv $(ERPREDICT)
	$(call table,fig-6.32.sh,$(M)/large-E$*.model $(DATA)/large-E$*-random.csv)
$(T)/pred-E1.3.csv: $(S)/fig-6.32.sh $(LIB) $(M)/large-no1.3.model $(DATA)/large-E1.3-random.csv $(ERPREDICT)
	$(call table,fig-6.32.sh,$(M)/large-no1.3.model $(DATA)/large-E1.3-random.csv)
$(T)/pred-quake-%A.csv: $(S)/fig-6.32.sh $(LIB) $(M)/mr-sine.model $(SHARED)/mr-quake/quake-%A.csv $(ERPREDICT)
	$(call table,fig-6.32.sh,$(M)/mr-sine.model $(SHARED)/mr-quake/quake-$*A.csv 20 30 4)
$(T)/ctl-dyke.csv: $(S)/fig-ctl-dyke.sh $(LIB) $(GM01) $(ERCONTROL)
	$(call table,fig-ctl-dyke.sh,$(GM01) none off on clipped-optimal)
$(T)/ctl-peaks.csv: $(S)/fig-ctl-peaks.sh $(LIB) $(GM01) $(ERCONTROL)
	$(call table,fig-ctl-peaks.sh,$(GM01))
$(T)/ctl-er.csv: $(S)/fig-ctl-er.sh $(LIB) $(GM02) $(ERCONTROL)
	$(call table,fig-ctl-er.sh,$(GM02))
# The measured MR damper against the static and the hysteretic models:
# 12 to 16 s of the quake at 0.2 and 1.0 A, every 2nd sample, and the
# errors over all the quake records; one cycle of two sinusoidal tests.
HYS = $(M)/mr-sine.model $(M)/mr-spencer.model $(M)/mr-bouc-wen.model
HYSQUAKE = $(SHARED)/mr-quake/quake-0.2A.csv $(SHARED)/mr-quake/quake-1.0A.csv
HYSLOOPS = $(SHARED)/mr-sine/sine-10mm-1Hz-0.5A.csv 8 9 $(SHARED)/mr-sine/sine-2mm-5Hz-1A.csv 1.6 1.8
$(T)/fig-mr-quake-hys.csv: $(S)/fig-mr-quake-hys.sh $(LIB) $(HYS) $(HYSQUAKE) $(ERPREDICT)
	$(call table,fig-mr-quake-hys.sh,$(HYS) 12 16 2 $(HYSQUAKE))
$(T)/fig-mr-quake-hys-e.csv: $(S)/fig-mr-quake-hys.sh $(LIB) $(HYS) $(QUAKE) $(ERPREDICT)
	$(call table,fig-mr-quake-hys.sh,-e $(HYS) $(QUAKE))
$(T)/fig-mr-loops-hys.csv: $(S)/fig-mr-loops-hys.sh $(LIB) $(M)/mr-sine.model $(M)/mr-spencer.model \
		$(filter %.csv,$(HYSLOOPS)) $(ERPREDICT)
	$(call table,fig-mr-loops-hys.sh,$(M)/mr-sine.model $(M)/mr-spencer.model $(HYSLOOPS))
$(T)/fig-annulus.csv: $(S)/fig-annulus.sh $(ERFLOW)
	$(call table,fig-annulus.sh,ratio)
$(T)/fig-annulus-n.csv: $(S)/fig-annulus.sh $(ERFLOW)
	$(call table,fig-annulus.sh,n)
$(T)/fig-B.9.csv: $(S)/fig-B.9.sh $(LIB) $(DATA)/duct-ramp.csv $(DATA)/duct-ramp-noisy.csv $(ERIDENT)
	$(call table,fig-B.9.sh,$(DATA)/duct-ramp.csv $(DATA)/duct-ramp-noisy.csv)

# ---- models (erfit) -------------------------------------------------------
# The dissertation's fit per field: degree 11 in x and v, 50 interpolation
# points each, inverse-distance interpolation (5.9); no E (degree 0).
$(M)/large-E%.model: $(DATA)/large-E%-sine.csv $(ERFIT)
	@mkdir -p $(M)
	$(ERFIT) --vars x,v --degree 11,11 --method shepard --nodes 50,50 <$< >$@.tmp && mv $@.tmp $@
# All fields but 1.3 kV/mm, E as a variable (Figure 6.35); least squares.
$(M)/large-no1.3.model: $(NO13_SINE) $(ERFIT)
	@mkdir -p $(M)
	for f in $(NO13_SINE); do grep -v '^#' $$f | sed 1d; done | \
	$(ERFIT) --names t,x,v,E,f --vars x,v,E --degree 11,11,4 >$@.tmp && mv $@.tmp $@
# The measured MR damper: the 30 sinusoidal tests (columns t, x, v, f, I).
$(M)/mr-sine.model: $(MRSINE) $(ERFIT)
	@mkdir -p $(M)
	for f in $(MRSINE); do sed 1d $$f; done | \
	$(ERFIT) --names t,x,v,f,I --vars x,v,I --degree 7,11,4 >$@.tmp && mv $@.tmp $@
# Its hysteretic models (erident hysteresis, alpha, c0, c1 linear in I, no
# lag): mr-spencer.model, mr-bouc-wen.model; some 15 and 9 s of CPU.
$(M)/mr-spencer.model $(M)/mr-bouc-wen.model: $(M)/mr-%.model: $(MRSINE) $(ERIDENT)
	@mkdir -p $(M)
	for f in $(MRSINE); do sed 1d $$f; done | \
	$(ERIDENT) hysteresis --names t,x,v,f,I --control I --model $* >$@.tmp && mv $@.tmp $@

# ---- metrics --------------------------------------------------------------
# Model errors (6.12) on the records they were fitted to and on records
# they had not seen: erpredict --summary, one row each.
# $(call summary,CASE,MODEL NAME,MODEL,RECORD)
summary = $(ERPREDICT) -m $(3) --summary <$(4) | sed '1d; s|^|$(1),$(2),$(4),|' >>$@.tmp
$(R)/metrics-models.csv: $(M)/large-E0.model $(M)/large-E3.2.model $(M)/large-no1.3.model \
		$(DATA)/large-E0-sine.csv $(DATA)/large-E3.2-sine.csv $(DATA)/large-E0-random.csv \
		$(DATA)/large-E3.2-random.csv $(DATA)/large-E1.3-random.csv $(ERPREDICT) \
		$(if $(HAVE_SHARED),$(M)/mr-sine.model $(QUAKE))
	@mkdir -p $(R)
	echo 'case,model,record,n,rmse,e,max_abs,clamped' >$@.tmp
	$(call summary,fit (Fig. 6.27-6.30),large-E0.model,$(M)/large-E0.model,$(DATA)/large-E0-sine.csv)
	$(call summary,fit (Fig. 6.27-6.30),large-E3.2.model,$(M)/large-E3.2.model,$(DATA)/large-E3.2-sine.csv)
	$(call summary,prediction (Fig. 6.32),large-E0.model,$(M)/large-E0.model,$(DATA)/large-E0-random.csv)
	$(call summary,prediction (Fig. 6.33),large-E3.2.model,$(M)/large-E3.2.model,$(DATA)/large-E3.2-random.csv)
	$(call summary,prediction (Fig. 6.35),large-no1.3.model,$(M)/large-no1.3.model,$(DATA)/large-E1.3-random.csv)
	$(if $(HAVE_SHARED),for f in $(QUAKE); do \
		$(ERPREDICT) -m $(M)/mr-sine.model --summary <$$f | \
		sed "1d; s|^|prediction (MR quake)$(comma)mr-sine.model$(comma)$$f$(comma)|" \
		>>$@.tmp; done)
	mv $@.tmp $@

# Identified parameters: the power law of the sample fluid, the duct
# windows summarised, and (SHARED) Stanway's model of the real MR damper.
$(R)/metrics-ident.csv: $(S)/ident-metrics.sh $(DATA)/flowcurves.csv $(DATA)/duct-ramp.csv \
		$(DATA)/duct-ramp-noisy.csv $(ERIDENT) $(if $(HAVE_SHARED),$(MRSINE) $(MRRHEO))
	@mkdir -p $(R)
	$(ENV) sh $(S)/ident-metrics.sh $(if $(HAVE_SHARED),--shared) >$@.tmp && mv $@.tmp $@

clean-report:
	rm -rf $(R)

.PHONY: report report-tables no-gnuplot clean-report
.DELETE_ON_ERROR:
