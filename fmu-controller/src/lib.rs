//! Controller cores: the neuro-fuzzy emotional-learning controller of the paper (Eqs. 5-10) and a PID controller.
