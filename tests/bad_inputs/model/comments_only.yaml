# a model
# nothing else
